#pragma once
// The drain map's classifier (docs/DRAIN_MAP.md): every void voxel of a part's box is classed by
// what keeps its powder in, from the geometry and two measured properties of the powder, its
// critical width w_c and its angle of repose (drainage/rules.hpp):
//  - enclosed: no path of void voxels reaches a box face;
//  - behind a throat: the widest way out of its pocket (the core its clearance climbs to, as in
//    docs/OPENINGS.md) passes an opening narrower than w_c;
//  - in a gravity pocket: below its spill level, the level a powder surface keeps there when it
//    rises from an exit at the angle of repose, over the highest floor on the way, through
//    passages at least w_c wide (the space balls w_c wide sweep on their way out) and from them
//    into the narrower nooks beside them;
//  - drains: none of these.
// The classes that do not depend on gravity are found once (ThroatMap); each build direction
// then costs one flood (ThroatMap::classify).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/vec3.hpp"
#include "drainage/void_space.hpp"
#include "voxel/brick_order.hpp"
#include "voxel/voxel_grid.hpp"

namespace tpms::drainage {

enum class VoxelClass : std::uint8_t { Solid = 0, Drains = 1, Pocket = 2, Throat = 3, Enclosed = 4 };
inline constexpr int kClasses = 5;
const char* class_name(VoxelClass c);  // "solid", "drains", "pocket", "throat", "enclosed"

using Progress = std::function<void(const std::string& stage)>;

class ThroatMap {
 public:
  // The void space (drainage/void_space.hpp); critical_width (m) > 0.
  ThroatMap(VoidSpace space, double critical_width, const Progress& progress = {});

  // The classes under gravity along −up (unit), the powder's surface standing at repose_deg
  // (0 ≤ angle ≤ 90; 90: a powder whose column stands, which no horizontal step lets out).
  std::vector<VoxelClass> classify(const Vec3& up, double repose_deg) const;

  const voxel::VoxelGrid& grid() const { return grid_; }

 private:
  voxel::VoxelGrid grid_;
  voxel::BrickOrder bricks_;
  // Per voxel, in brick order (the floods' order): what lets its powder out, without gravity.
  std::vector<std::uint8_t> reach_;
};

}  // namespace tpms::drainage
