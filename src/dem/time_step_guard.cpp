#include "dem/time_step_guard.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <numbers>

#include "common/error.hpp"
#include "dem/contact_constants.hpp"

namespace tpms::dem {

double rayleigh_time(const Material& m, double radius) {
  const double shear_modulus = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  return std::numbers::pi * radius * std::sqrt(m.density / shear_modulus) / (0.1631 * m.poisson_ratio + 0.8766);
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
    std::snprintf(limit, sizeof limit, "; the limit is %.2f: use a time step below %.3g us", kRayleighErrorFraction,
                  kRayleighErrorFraction * t_r * 1e6);
    throw Error(std::string(text) + limit);
  }
  if (fraction > kRayleighWarnFraction) {
    char note[160];
    std::snprintf(note, sizeof note, "; above %.2f contacts are poorly resolved", kRayleighWarnFraction);
    warning = std::string("warning: ") + text + note;
  }
  return fraction;
}

double hertz_contact_time(const Material& m, double radius, double speed) {
  const double e_star = ContactConstants::from(m).e_star;
  const double meff = 0.5 * sphere_mass(m.density, 2.0 * radius), reff = 0.5 * radius;
  return 2.868 * std::pow(meff * meff / (reff * e_star * e_star * speed), 0.2);
}

namespace {
// Throws Error with the printf-formatted message.
[[noreturn]] [[gnu::format(printf, 1, 2)]] void refuse(const char* format, ...) {
  char text[400];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  throw Error(text);
}

// How many steps a Hertz impact of two of the smallest spheres at `speed` lasts (infinity
// without one).
double impact_steps(const Material& m, double min_radius, double speed, double dt) {
  return speed > 0.0 ? hertz_contact_time(m, min_radius, speed) / dt : std::numeric_limits<double>::infinity();
}

// The warning for a motion of the part near what the time step resolves (empty when it is
// not): `smooth` steps in its fastest smooth change (a cycle, a tilt ramp), named by `per`.
std::string near_limits(const char* motion, double smooth, const char* per, double impact, double per_impact) {
  if (smooth >= kWarnStepsPerCycle && per_impact >= kWarnStepsPerImpact) return {};
  char text[400];
  std::snprintf(text, sizeof text,
                "warning: the %s is near what the time step resolves: %.3g steps %s (warned below %.0f), "
                "impacts at %.3g m/s last %.3g steps (warned below %.0f)",
                motion, smooth, per, kWarnStepsPerCycle, impact, per_impact, kWarnStepsPerImpact);
  return text;
}
}  // namespace

void check_vibration(double dt, const Material& m, double min_radius, const Vibration& v, std::string& warning) {
  warning.clear();
  const double f_max = v.max_frequency();
  const double per_cycle = 1.0 / (f_max * dt);
  const double impact = 2.0 * v.peak_speed();
  const double per_impact = impact_steps(m, min_radius, impact, dt);
  if (per_cycle < kMinStepsPerCycle) {
    refuse(
        "a vibration at %.4g Hz gives %.3g steps of %.3g us per cycle; at least %.0f are needed "
        "(allowed: up to %.4g Hz at this time step, or a smaller time step)",
        f_max, per_cycle, dt * 1e6, kMinStepsPerCycle, 1.0 / (kMinStepsPerCycle * dt));
  }
  if (per_impact < kMinStepsPerImpact) {
    refuse(
        "a vibration of peak speed %.3g m/s (amplitude %.3g um at %.4g Hz) makes impacts at %.3g m/s "
        "that last %.3g steps of %.3g us; at least %.0f are needed (allowed: a smaller amplitude or "
        "frequency, or a smaller time step)",
        v.peak_speed(), v.amplitude * 1e6, f_max, impact, per_impact, dt * 1e6, kMinStepsPerImpact);
  }
  warning = near_limits("vibration", per_cycle, "per cycle", impact, per_impact);
}

void check_rotation(double dt, const Material& m, double min_radius, const Rotation& r, double reach,
                    std::string& warning) {
  warning.clear();
  const double per_ramp = r.shortest_ramp() / dt;
  const double impact = 2.0 * r.max_rate() * reach;
  const double per_impact = impact_steps(m, min_radius, impact, dt);
  if (per_ramp < kMinStepsPerCycle) {
    refuse(
        "a tilt ramp of %.3g s spans %.3g steps of %.3g us; at least %.0f are needed (allowed: "
        "ramps of %.3g s or longer at this time step)",
        r.shortest_ramp(), per_ramp, dt * 1e6, kMinStepsPerCycle, kMinStepsPerCycle * dt);
  }
  if (per_impact < kMinStepsPerImpact) {
    refuse(
        "a rotation of peak rate %.3g rad/s moves the walls %.3g mm from its centre at %.3g m/s: "
        "impacts at %.3g m/s last %.3g steps of %.3g us; at least %.0f are needed (allowed: a "
        "slower rotation or a smaller time step)",
        r.max_rate(), reach * 1e3, r.max_rate() * reach, impact, per_impact, dt * 1e6, kMinStepsPerImpact);
  }
  warning = near_limits("rotation", per_ramp, "in the shortest tilt ramp", impact, per_impact);
}

}  // namespace tpms::dem
