#pragma once
// Normal slot: Hertz spring with viscoelastic damping (SPEC §2; the formulas and their order
// are those of LIGGGHTS 3.8.0 normal_model_hertz.h).
#include <cmath>

#include "dem/contact_constants.hpp"

namespace tpms::dem {

struct HertzNormal {
  double kn;       // 4/3 E* √(R*δ)
  double kt;       // S_t = 8 G* √(R*δ), the tangential stiffness
  double gamma_t;  // −2√(5/6) β √(S_t m*)
  double force;    // k_n δ − γ_n v_n, repulsive positive; cohesion not included
};

// vn = (v_i − v_j)·n with n pointing from j to i: negative while the spheres approach, so the
// damping term resists approach and separation alike. sqrt_meff = √m*.
inline HertzNormal hertz_normal(const ContactConstants& c, double overlap, double reff,
                                double sqrt_meff, double vn) {
  const double sqrtval = std::sqrt(reff * overlap);
  const double quarter = std::sqrt(sqrtval);  // (R*δ)^{1/4}: √(S m*) = √(2E* or 8G*) √m* quarter
  const double kn = 4.0 / 3.0 * c.e_star * sqrtval;
  const double kt = 8.0 * c.g_star * sqrtval;  // S_t
  const double gamma_n = c.damp_n * sqrt_meff * quarter;
  const double gamma_t = c.damp_t * sqrt_meff * quarter;
  return HertzNormal{kn, kt, gamma_t, -gamma_n * vn + kn * overlap};
}

}  // namespace tpms::dem
