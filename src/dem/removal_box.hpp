#pragma once
// The box a particle's centre must stay in (PHYSICS.md §5.3: the cube's faces are open and a
// particle whose centre leaves the cube is removed for good).
#include "common/vec3.hpp"

namespace tpms::dem {

struct RemovalBox {
  Vec3 lo, hi;
  bool contains(const Vec3& x) const { return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all(); }
};

}  // namespace tpms::dem
