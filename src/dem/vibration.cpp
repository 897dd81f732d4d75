#include "dem/vibration.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "common/number_text.hpp"

namespace tpms::dem {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}  // namespace

double Vibration::end() const {
  const double k = sweep_rate(), span = stop - start;
  const double cycles = frequency * span + 0.5 * k * span * span;
  // A span of whole cycles ends where it is asked to, not one cycle later by round-off.
  const double n = std::max(1.0, std::ceil(cycles - 1e-9 * std::max(1.0, cycles)));
  // f₀τ + ½kτ² = n, the root written so that k → 0 gives n/f₀ without cancellation.
  return start + 2.0 * n / (frequency + std::sqrt(frequency * frequency + 2.0 * k * n));
}

Vec3 Vibration::displacement(double t) const {
  if (!active() || t < start || t > end()) return Vec3::Zero();
  const double tau = t - start;
  return amplitude * (1.0 - std::cos(kTwoPi * (frequency * tau + 0.5 * sweep_rate() * tau * tau))) * direction;
}

Vec3 Vibration::velocity(double t) const {
  if (!active() || t < start || t > end()) return Vec3::Zero();
  const double tau = t - start, k = sweep_rate();
  const double phase = kTwoPi * (frequency * tau + 0.5 * k * tau * tau);
  return amplitude * kTwoPi * (frequency + k * tau) * std::sin(phase) * direction;
}

Vec3 Vibration::acceleration(double t) const {
  if (!active() || t < start || t > end()) return Vec3::Zero();
  const double tau = t - start, k = sweep_rate();
  const double phase = kTwoPi * (frequency * tau + 0.5 * k * tau * tau);
  const double rate = kTwoPi * (frequency + k * tau);
  return amplitude * (kTwoPi * k * std::sin(phase) + rate * rate * std::cos(phase)) * direction;
}

double Vibration::max_frequency() const { return std::max(frequency, frequency + sweep_rate() * (end() - start)); }

double Vibration::peak_acceleration() const {
  const double rate = kTwoPi * max_frequency();
  return amplitude * (kTwoPi * std::abs(sweep_rate()) + rate * rate);
}

double Vibration::peak_speed() const { return amplitude * kTwoPi * max_frequency(); }

void validate(const Vibration& v) {
  if (!v.direction.allFinite() || std::abs(v.direction.norm() - 1.0) > 1e-12)
    throw Error("the vibration direction must be a finite unit vector");
  if (!(v.amplitude > 0.0) || !std::isfinite(v.amplitude))
    throw Error("vibration amplitude " + exact(v.amplitude) + " m is not allowed (allowed: > 0)");
  if (!(v.frequency > 0.0) || !std::isfinite(v.frequency))
    throw Error("vibration frequency " + exact(v.frequency) + " Hz is not allowed (allowed: > 0)");
  if (!(v.sweep_to > 0.0) || !std::isfinite(v.sweep_to))
    throw Error("vibration sweep end frequency " + exact(v.sweep_to) + " Hz is not allowed (allowed: > 0)");
  if (!(v.start >= 0.0) || !std::isfinite(v.start))
    throw Error("vibration start " + exact(v.start) + " s is not allowed (allowed: >= 0)");
  if (!(v.stop > v.start) || !std::isfinite(v.stop))
    throw Error("vibration stop " + exact(v.stop) + " s is not allowed (allowed: after the start, " + exact(v.start) +
                " s)");
  // A down-sweep must keep its frequency positive to the end of its last cycle.
  if (v.frequency + v.sweep_rate() * (v.end() - v.start) <= 0.0)
    throw Error("the vibration sweep from " + exact(v.frequency) + " Hz to " + exact(v.sweep_to) +
                " Hz reaches 0 Hz before its last cycle ends (allowed: a sweep that stays above 0 Hz)");
}

}  // namespace tpms::dem
