#pragma once
// Normal slot: Hertz spring with viscoelastic damping (PHYSICS.md §2; the formulas and their order
// are those of LIGGGHTS 3.8.0 normal_model_hertz.h). T: double, Lanes or FloatLanes (lanes.hpp); the
// constants are formed in double and rounded to T's scalar once.
#include "dem/contact_constants.hpp"
#include "dem/lanes.hpp"

namespace tpms::dem {

template <class T>
struct HertzNormal {
  T kn;       // 4/3 E* √(R*δ)
  T kt;       // S_t = 8 G* √(R*δ), the tangential stiffness
  T gamma_t;  // −2√(5/6) β √(S_t m*)
  T force;    // k_n δ − γ_n v_n, repulsive positive; cohesion not included
};

// vn = (v_i − v_j)·n with n pointing from j to i: negative while the spheres approach, so the
// damping term resists approach and separation alike. sqrt_meff = √m*.
template <class T>
HertzNormal<T> hertz_normal(const ContactConstants& c, T overlap, T reff, T sqrt_meff, T vn) {
  using S = scalar_of<T>;
  const T sqrtval = sqrt_of(reff * overlap);
  const T quarter = sqrt_of(sqrtval);  // (R*δ)^{1/4}: √(S m*) = √(2E* or 8G*) √m* quarter
  const T kn = S(4.0 / 3.0 * c.e_star) * sqrtval;
  const T kt = S(8.0 * c.g_star) * sqrtval;  // S_t
  const T gamma_n = S(c.damp_n) * sqrt_meff * quarter;
  const T gamma_t = S(c.damp_t) * sqrt_meff * quarter;
  return HertzNormal<T>{kn, kt, gamma_t, -gamma_n * vn + kn * overlap};
}

}  // namespace tpms::dem
