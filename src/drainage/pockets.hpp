#pragma once
// The retained regions of a drain map: the connected pieces (voxels sharing a face) of each
// class that keeps powder in (pocket, throat, enclosed), largest first.
#include <array>
#include <cstddef>
#include <vector>

#include "common/vec3.hpp"
#include "drainage/drain_classes.hpp"

namespace tpms::drainage {

struct Region {
  VoxelClass kind = VoxelClass::Pocket;
  std::size_t voxels = 0;
  Vec3 centroid;  // m, the part's frame (the scene's)
  Vec3 lo, hi;    // m: the box of its voxels
};

// The `most` largest regions (most = 0: all), by voxel count, ties in the order of their
// lowest voxel index.
std::vector<Region> retained_regions(const voxel::VoxelGrid& grid, const std::vector<VoxelClass>& classes,
                                     std::size_t most);

}  // namespace tpms::drainage
