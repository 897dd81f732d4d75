#include "packing/openings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "common/distance_transform.hpp"
#include "common/error.hpp"
#include "common/number_text.hpp"
#include "surface/shell_spec.hpp"
#include "voxel/widest_path.hpp"

namespace tpms::packing {
namespace {

// g is kept in steps of voxel / kStepsPerVoxel, in 16 bits (up to 4 096 voxels of clearance;
// kMaxLevel also stands for "no wall at all"; voxel/widest_path.hpp walks it).
constexpr int kStepsPerVoxel = 16;
constexpr int kMaxLevel = 65535;

// g of every voxel in steps of voxel / kStepsPerVoxel (0 inside a wall sphere): the distance to
// the surface of the nearest of the wall spheres that are the nearest centres of the voxel and
// of its 26 neighbours (the nearest centre is not always the nearest surface where sizes
// differ, and a centre is placed in its voxel before the nearest one is found).
std::vector<std::uint16_t> clearance_levels(const voxel::VoxelGrid& g, const WallSpheres& wall, double voxel) {
  std::vector<int> seed(g.count(), -1);
  for (std::size_t w = 0; w < wall.x.size(); ++w) seed[g.index_of(wall.x[w])] = static_cast<int>(w);
  const std::vector<int> nearest = nearest_seed(g.n(), std::move(seed));
  std::vector<std::uint16_t> level(g.count());
  const double step = voxel / kStepsPerVoxel;
#pragma omp parallel for schedule(static)
  for (std::int64_t v = 0; v < static_cast<std::int64_t>(g.count()); ++v) {
    const Vec3 x = g.centre(v);
    double clearance = std::numeric_limits<double>::infinity();
    g.for_block(v, [&](std::size_t u, int, int, int) {
      const int w = nearest[u];
      if (w >= 0) clearance = std::min(clearance, (x - wall.x[w]).norm() - wall.radius[w]);
    });
    level[v] = static_cast<std::uint16_t>(std::clamp(std::floor(clearance / step), 0.0, double(kMaxLevel)));
  }
  return level;
}

}  // namespace

std::vector<double> exit_widths(const surface::Box& box, const WallSpheres& wall, const std::vector<Vec3>& trapped,
                                double voxel, OpeningsGrid* grid,
                                const std::function<void(const std::string&)>& progress) {
  if (!(voxel > 0.0)) throw Error("the openings voxel " + exact(voxel) + " m is not allowed (allowed: > 0)");
  const voxel::VoxelGrid g(box, voxel, "openings");
  if (grid) *grid = OpeningsGrid{g.n(), voxel};
  if (progress) progress("distances to the wall");
  const std::vector<std::uint16_t> level = clearance_levels(g, wall, voxel);
  if (progress) progress("widest ways out");
  const std::vector<std::uint16_t> best = voxel::widest_exit(g, level);
  if (progress) progress("pockets");
  voxel::PocketCores cores(g, level);
  std::vector<double> width;
  width.reserve(trapped.size());
  const double step = voxel / kStepsPerVoxel;
  for (const Vec3& x : trapped) {
    // Open: no gap on the way out narrower than the pocket's core itself (a pocket that opens
    // onto a face), or no wall within the levels' range.
    const std::int32_t c = cores.of(g.index_of(x));
    const bool open = best[c] == level[c] || best[c] == kMaxLevel;
    width.push_back(open ? std::numeric_limits<double>::infinity() : 2.0 * step * best[c]);
  }
  return width;
}

std::vector<double> exit_widths(const Scene& scene, double voxel_over_d, OpeningsGrid* grid,
                                const std::function<void(const std::string&)>& progress) {
  WallSpheres wall;
  std::vector<Vec3> trapped;
  for (std::size_t i = 0; i < scene.x.size(); ++i) {
    if (scene.role[i] == Role::Wall) {
      wall.x.push_back(scene.x[i]);
      wall.radius.push_back(scene.radius[i]);
    } else {
      trapped.push_back(scene.x[i]);
    }
  }
  return exit_widths(surface::clip_box(scene.config.shell), wall, trapped, voxel_over_d * scene.config.diameter, grid,
                     progress);
}

}  // namespace tpms::packing
