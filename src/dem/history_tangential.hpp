#pragma once
// Tangential slot: a spring displacement stored per contact with a Coulomb cap (SPEC §2; the
// update order is that of LIGGGHTS 3.8.0 tangential_model_history.h).
#include <cmath>

#include "common/vec3.hpp"

namespace tpms::dem {

// shear: the stored displacement ξ of this contact; vtr: relative tangential velocity of the
// contact point; n: unit normal. cap_force: the normal force the cap sees (|F| ≤ μ|cap_force|).
// update is false for the set-up force evaluation before the first step, as in LIGGGHTS.
inline Vec3 history_tangential(Vec3& shear, const Vec3& vtr, const Vec3& n, double kt,
                               double gamma_t, double cap_force, double mu, double dt,
                               bool update) {
  if (update) {
    shear += vtr * dt;
    const double along_normal = shear.dot(n);  // project back onto the current tangent plane
    shear -= along_normal * n;
  }
  // |k_t ξ| > μ|F_n| compared squared: the square root is needed only while sliding.
  const double shear_squared = shear.squaredNorm();
  const double ft_cap = mu * std::abs(cap_force);
  Vec3 ft = -kt * shear;
  if (kt * kt * shear_squared > ft_cap * ft_cap) {
    // Sliding: the force is the cap, no damping, and ξ is reset to match it.
    if (shear_squared != 0.0) {
      const double ratio = ft_cap / (kt * std::sqrt(shear_squared));
      ft *= ratio;
      if (update) shear *= ratio;
    } else {
      ft.setZero();
    }
  } else {
    ft -= gamma_t * vtr;
  }
  return ft;
}

}  // namespace tpms::dem
