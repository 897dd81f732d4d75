#pragma once
// The pair constants of the contact law, derived once from the material (SPEC §2): every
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

  static ContactConstants from(const Material& m) {
    const double e = m.youngs_modulus, nu = m.poisson_ratio;
    const double ln_e = std::log(m.restitution);
    const double pi = std::numbers::pi;
    return ContactConstants{
        1.0 / ((1.0 - nu * nu) / e + (1.0 - nu * nu) / e),
        1.0 / (2.0 * (2.0 - nu) * (1.0 + nu) / e + 2.0 * (2.0 - nu) * (1.0 + nu) / e),
        ln_e / std::sqrt(ln_e * ln_e + pi * pi),
        m.friction,
        m.rolling_friction,
        m.cohesion_energy_density};
  }
};

}  // namespace tpms::dem
