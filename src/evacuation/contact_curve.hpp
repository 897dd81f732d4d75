#pragma once
// The PHYSICS.md §2 check as the engine sees it: two equal spheres of the material, pulled together
// by SJKR cohesion from just touching, settle where Hertz balances it. Measured, not solved.
#include "dem/material.hpp"

namespace tpms::evacuation {

struct ContactCurvePoint {
  double overlap_over_d;     // δ/d_p at rest
  double force_over_weight;  // the Hertz (= cohesive) force at rest / m g
};

ContactCurvePoint settle_cohesive_pair(const dem::Material& material, double diameter);

}  // namespace tpms::evacuation
