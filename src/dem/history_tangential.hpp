#pragma once
// Tangential slot: a spring displacement stored per contact with a Coulomb cap (PHYSICS.md §2; the
// update order is that of LIGGGHTS 3.8.0 tangential_model_history.h). T: double, Lanes or
// FloatLanes (lanes.hpp).
#include "dem/lane_vec3.hpp"

namespace tpms::dem {

// shear: the stored displacement ξ of this contact; vtr: relative tangential velocity of the
// contact point; n: unit normal. cap_force: the normal force the cap sees (|F| ≤ μ|cap_force|).
// update is false for the set-up force evaluation before the first step, as in LIGGGHTS.
template <class T>
V3<T> history_tangential(V3<T>& shear, const V3<T>& vtr, const V3<T>& n, T kt, T gamma_t, T cap_force, double mu,
                         double dt, bool update) {
  using S = scalar_of<T>;
  if (update) {
    shear += vtr * S(dt);
    const T along_normal = dot(shear, n);  // project back onto the current tangent plane
    shear -= along_normal * n;
  }
  // |k_t ξ| > μ|F_n| compared squared (false for ξ = 0, so the ratio below is finite where
  // it is used). Where lanes differ, both outcomes are computed and one is selected.
  const T shear_squared = squared_norm(shear);
  const T ft_cap = S(mu) * abs_of(cap_force);
  const auto sliding = kt * kt * shear_squared > ft_cap * ft_cap;
  const V3<T> ft = -kt * shear;
  if (!any(sliding)) return ft - gamma_t * vtr;  // most contacts stick: skip a √ and a ÷
  // Sliding: the force is the cap, no damping, and ξ is reset to match it.
  const T ratio = ft_cap / (kt * sqrt_of(shear_squared));
  if (update) shear = select(sliding, shear * ratio, shear);
  return select(sliding, ft * ratio, ft - gamma_t * vtr);
}

}  // namespace tpms::dem
