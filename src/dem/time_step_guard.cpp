#include "dem/time_step_guard.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/error.hpp"

namespace tpms::dem {

double rayleigh_time(const Material& m, double radius) {
  const double shear_modulus = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  return std::numbers::pi * radius * std::sqrt(m.density / shear_modulus) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

double check_time_step(double dt, const Material& m, double min_radius, std::string& warning) {
  warning.clear();
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw Error("time step " + std::to_string(dt) + " s is invalid: it must be > 0");
  const double t_r = rayleigh_time(m, min_radius);
  const double fraction = dt / t_r;
  char text[400];
  std::snprintf(text, sizeof text,
                "time step %.3g us is %.3f of the Rayleigh time %.3g us of the smallest particle "
                "(R = %.3g um)",
                dt * 1e6, fraction, t_r * 1e6, min_radius * 1e6);
  if (fraction > kRayleighErrorFraction) {
    char limit[160];
    std::snprintf(limit, sizeof limit, "; the limit is %.2f: use a time step below %.3g us",
                  kRayleighErrorFraction, kRayleighErrorFraction * t_r * 1e6);
    throw Error(std::string(text) + limit);
  }
  if (fraction > kRayleighWarnFraction) {
    char note[160];
    std::snprintf(note, sizeof note, "; above %.2f contacts are poorly resolved", kRayleighWarnFraction);
    warning = std::string("warning: ") + text + note;
  }
  return fraction;
}

}  // namespace tpms::dem
