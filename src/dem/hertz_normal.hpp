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
// damping term resists approach and separation alike.
inline HertzNormal hertz_normal(const ContactConstants& c, double overlap, double reff,
                                double meff, double vn) {
  constexpr double kSqrtFiveSixths = 0.91287092917527685576;
  const double sqrtval = std::sqrt(reff * overlap);
  const double sn = 2.0 * c.e_star * sqrtval;
  const double st = 8.0 * c.g_star * sqrtval;
  const double kn = 4.0 / 3.0 * c.e_star * sqrtval;
  const double gamma_n = -2.0 * kSqrtFiveSixths * c.beta * std::sqrt(sn * meff);
  const double gamma_t = -2.0 * kSqrtFiveSixths * c.beta * std::sqrt(st * meff);
  return HertzNormal{kn, st, gamma_t, -gamma_n * vn + kn * overlap};
}

}  // namespace tpms::dem
