#pragma once
// Rolling slot: none, or the constant directional torque (CDT) model of LIGGGHTS 3.8.0
// rolling_model_cdt.h: a torque μ_r k_n δ R* opposing the relative rotation, with its
// component along the normal (torsion) removed.
#include <cmath>

#include "common/vec3.hpp"

namespace tpms::dem {

struct NoRolling {
  static constexpr bool active = false;
};

struct CdtRolling {
  static constexpr bool active = true;
  // Torque to subtract from i (and add to j); w_rel = ω_i − ω_j (ω_i for a wall).
  static Vec3 torque(const Vec3& w_rel, const Vec3& n, double mu_r, double kn, double overlap,
                     double reff) {
    const double w_mag = w_rel.norm();
    if (!(w_mag > 0.0)) return Vec3::Zero();
    Vec3 t = w_rel * (mu_r * kn * overlap * reff / w_mag);
    const double along_normal = t.dot(n);
    t -= along_normal * n;
    return t;
  }
};

}  // namespace tpms::dem
