#pragma once
// True (Euclidean) signed distance from a point to a level set {f = c} of a TPMS field, by
// closest-point projection: no f/|∇f| shortcut.
#include "common/vec3.hpp"
#include "surface/tpms.hpp"

namespace tpms::surface {

struct LevelSetDistance {
  double distance;  // signed: positive where f > c (m)
  Vec3 foot;        // closest point on {f = c}; meaningful only when exact
  bool exact;       // false: |distance| is only a lower bound, known to be ≥ cutoff
};

// Points that a Taylor bound (|f(y) − f(x)| ≤ |∇f(x)|r + H r²/2 within r of x, H the Hessian
// bound) already shows to be at least `cutoff` from the level set are not projected: that
// lower bound is returned with exact = false.
// `start`, if given, is where the foot-point search begins (the foot found for a nearby
// earlier query): the same foot, reached in fewer steps.
LevelSetDistance distance_to_level_set(const Tpms& tpms, double level, const Vec3& x, double cutoff,
                                       const Vec3* start = nullptr);

}  // namespace tpms::surface
