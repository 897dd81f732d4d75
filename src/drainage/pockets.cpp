#include "drainage/pockets.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace tpms::drainage {

std::vector<Region> retained_regions(const voxel::VoxelGrid& grid, const std::vector<VoxelClass>& classes,
                                     std::size_t most) {
  const auto retained = [](VoxelClass c) { return c != VoxelClass::Solid && c != VoxelClass::Drains; };
  // Union-find over the voxels (parent[v] == v: a root), linking each to its lower face
  // neighbours of the same class; the root is then the lowest voxel of its region.
  std::vector<std::uint32_t> parent(grid.count());
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  const std::array<std::int64_t, 3> stride = grid.stride();
  for (std::size_t v = 0; v < grid.count(); ++v) {
    if (!retained(classes[v])) continue;
    const std::array<int, 3> c = grid.cell(v);
    for (int a = 0; a < 3; ++a) {
      if (c[a] == 0) continue;
      const std::size_t u = v - stride[a];
      if (classes[u] != classes[v]) continue;
      const std::uint32_t ru = find(static_cast<std::uint32_t>(u)), rv = find(static_cast<std::uint32_t>(v));
      if (ru != rv) parent[std::max(ru, rv)] = std::min(ru, rv);
    }
  }
  std::unordered_map<std::uint32_t, std::size_t> slot;  // root -> its region
  std::vector<Region> regions;
  std::vector<Vec3> sum;
  for (std::size_t v = 0; v < grid.count(); ++v) {
    if (!retained(classes[v])) continue;
    const std::uint32_t r = find(static_cast<std::uint32_t>(v));
    const Vec3 x = grid.centre(v);
    const auto [it, added] = slot.try_emplace(r, regions.size());
    if (added) {
      regions.push_back(Region{classes[v], 0, Vec3::Zero(), x, x});
      sum.push_back(Vec3::Zero());
    }
    Region& g = regions[it->second];
    ++g.voxels;
    sum[it->second] += x;
    g.lo = g.lo.cwiseMin(x);
    g.hi = g.hi.cwiseMax(x);
  }
  const double half = 0.5 * grid.voxel();
  for (std::size_t i = 0; i < regions.size(); ++i) {
    regions[i].centroid = sum[i] / static_cast<double>(regions[i].voxels);
    regions[i].lo.array() -= half;
    regions[i].hi.array() += half;
  }
  std::stable_sort(regions.begin(), regions.end(),
                   [](const Region& a, const Region& b) { return a.voxels > b.voxels; });
  if (most > 0 && regions.size() > most) regions.resize(most);
  return regions;
}

}  // namespace tpms::drainage
