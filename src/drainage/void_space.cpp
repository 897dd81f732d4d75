#include "drainage/void_space.hpp"

#include <algorithm>
#include <memory>

#include "surface/part_solid.hpp"

namespace tpms::drainage {
namespace {

std::vector<std::uint32_t> boundary_voxels(const voxel::VoxelGrid& grid, const std::vector<std::uint8_t>& is_void) {
  std::vector<std::uint32_t> out;
  for (std::size_t v = 0; v < grid.count(); ++v) {
    if (is_void[v]) continue;
    bool next_to_void = false;
    grid.for_faces(v, [&](std::size_t u) { next_to_void = next_to_void || is_void[u]; });
    if (next_to_void) out.push_back(static_cast<std::uint32_t>(v));
  }
  return out;
}

}  // namespace

VoidSpace void_space(const config::SceneConfig& config, double voxel) {
  VoidSpace s{voxel::VoxelGrid::centred(surface::clip_box(config.shell), voxel, "drain-map"), {}, {}, {}};
  // The wall thickness does not matter here (wall and side B are both solid to the powder).
  std::unique_ptr<const surface::Regions> regions;
  if (config.shell.part) regions = std::make_unique<const surface::PartSolid>(*config.shell.part, voxel, voxel, voxel);
  else regions = std::make_unique<const surface::Shell>(surface::make_shell(config.shell));
  const surface::Region side = config.shell.part ? surface::Region::SideA : config.kept_side;
  s.is_void.resize(s.grid.count());
#pragma omp parallel for schedule(dynamic, 4096)
  for (std::int64_t v = 0; v < static_cast<std::int64_t>(s.grid.count()); ++v)
    s.is_void[v] = regions->classify(s.grid.centre(v)) == side;
  s.boundary = boundary_voxels(s.grid, s.is_void);
  s.depth.resize(s.boundary.size());
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(s.boundary.size()); ++k)
    s.depth[k] =
        static_cast<float>(std::min(voxel, regions->side_distance(s.grid.centre(s.boundary[k]), side, 2.0 * voxel)));
  return s;
}

VoidSpace void_space(const voxel::VoxelGrid& grid, std::vector<std::uint8_t> is_void) {
  VoidSpace s{grid, std::move(is_void), {}, {}};
  s.boundary = boundary_voxels(s.grid, s.is_void);
  s.depth.assign(s.boundary.size(), static_cast<float>(0.5 * grid.voxel()));
  return s;
}

}  // namespace tpms::drainage
