#pragma once
// Two walks over a voxel clearance field shared by the openings (docs/OPENINGS.md) and the
// drain map (docs/DRAIN_MAP.md). A level is a clearance in small integer steps (0: no room).
#include <cstdint>
#include <vector>

#include "voxel/voxel_grid.hpp"

namespace tpms::voxel {

// b of every voxel: the largest level a path of face-sharing voxels from it to a box face can
// keep all the way (the widest path), by a flood from the face voxels that always takes the
// widest voxel reached so far (a bucket queue over the levels). 0 where no path keeps any.
std::vector<std::uint16_t> widest_exit(const VoxelGrid& grid, const std::vector<std::uint16_t>& level);

// The pocket core of each voxel: steepest ascent of the level over the 26 neighbours (the
// first of equal ones, in VoxelGrid::for_block's order) to a local maximum. Cores found are
// remembered along the way, so a whole grid costs one pass.
class PocketCores {
 public:
  PocketCores(const VoxelGrid& grid, const std::vector<std::uint16_t>& level)
      : grid_(grid), level_(level), core_(grid.count(), -1) {}
  std::int32_t of(std::size_t voxel);

 private:
  const VoxelGrid& grid_;
  const std::vector<std::uint16_t>& level_;
  std::vector<std::int32_t> core_;  // -1: not yet known
  std::vector<std::size_t> path_;
};

}  // namespace tpms::voxel
