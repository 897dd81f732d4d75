#pragma once
// Rolling slot: none, or the constant directional torque (CDT) model of LIGGGHTS 3.8.0
// rolling_model_cdt.h: a torque μ_r k_n δ R* opposing the relative rotation, with its
// component along the normal (torsion) removed. T: double, Lanes or FloatLanes (lanes.hpp).
#include "dem/lane_vec3.hpp"

namespace tpms::dem {

struct NoRolling {
  static constexpr bool active = false;
};

struct CdtRolling {
  static constexpr bool active = true;
  // Torque to subtract from i (and add to j); w_rel = ω_i − ω_j (ω_i for a wall). Zero
  // without relative rotation.
  template <class T>
  static V3<T> torque(const V3<T>& w_rel, const V3<T>& n, double mu_r, T kn, T overlap, T reff) {
    using S = scalar_of<T>;
    const T w_mag = sqrt_of(squared_norm(w_rel));
    V3<T> t = w_rel * (S(mu_r) * kn * overlap * reff / w_mag);
    const T along_normal = dot(t, n);
    t -= along_normal * n;
    const T zero = broadcast<T>(0.0);
    return select(w_mag > S(0), t, V3<T>{zero, zero, zero});
  }
};

}  // namespace tpms::dem
