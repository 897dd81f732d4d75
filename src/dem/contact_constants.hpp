#pragma once
// The pair constants of the contact law, derived once from the material (PHYSICS.md §2): every
// pair and wall contact shares them because there is one material.
#include <cmath>
#include <numbers>

#include "dem/material.hpp"

namespace tpms::dem {

struct ContactConstants {
  double e_star;            // E* = 1 / ((1−ν²)/E + (1−ν²)/E)
  double g_star;            // 1/G* = 2(2−ν)(1+ν)/E + 2(2−ν)(1+ν)/E
  double beta;              // β = ln e / √(ln²e + π²)  (≤ 0)
  double friction;          // μ
  double rolling_friction;  // μ_r
  double cohesion;          // k_c (J/m³)
  // γ_n = −2√(5/6) β √(S_n m*) = damp_n √m* (R*δ)^{1/4} with damp_n = −2√(5/6) β √(2E*),
  // and γ_t likewise with √(8G*): the same law with two square roots fewer per contact.
  double damp_n;
  double damp_t;

  static ContactConstants from(const Material& m) {
    const double e = m.youngs_modulus, nu = m.poisson_ratio;
    const double ln_e = std::log(m.restitution);
    const double pi = std::numbers::pi;
    constexpr double kSqrtFiveSixths = 0.91287092917527685576;
    ContactConstants c;
    c.e_star = 1.0 / ((1.0 - nu * nu) / e + (1.0 - nu * nu) / e);
    c.g_star = 1.0 / (2.0 * (2.0 - nu) * (1.0 + nu) / e + 2.0 * (2.0 - nu) * (1.0 + nu) / e);
    c.beta = ln_e / std::sqrt(ln_e * ln_e + pi * pi);
    c.friction = m.friction;
    c.rolling_friction = m.rolling_friction;
    c.cohesion = m.cohesion_energy_density;
    c.damp_n = -2.0 * kSqrtFiveSixths * c.beta * std::sqrt(2.0 * c.e_star);
    c.damp_t = -2.0 * kSqrtFiveSixths * c.beta * std::sqrt(8.0 * c.g_star);
    return c;
  }
};

}  // namespace tpms::dem
