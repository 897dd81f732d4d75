#include "dem/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "common/number_text.hpp"

namespace tpms::dem {

namespace {
// The keys with the implicit (0 s, 0 rad) in front when the first is later than t = 0.
struct Ramp {
  TiltKey a, b;
  bool found = false;
};
Ramp ramp_at(const std::vector<TiltKey>& keys, double t) {
  TiltKey before{0.0, 0.0};
  for (const TiltKey& k : keys) {
    if (t < k.time) return {before, k, true};
    before = k;
  }
  return {before, before, false};
}
Mat3 turn_about(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }
}  // namespace

double Rotation::angle(double t) const {
  const Ramp r = ramp_at(tilt, t);
  if (!r.found) return r.a.angle;
  const double s = (t - r.a.time) / (r.b.time - r.a.time);
  return r.a.angle + (r.b.angle - r.a.angle) * s * s * (3.0 - 2.0 * s);
}

double Rotation::angle_rate(double t) const {
  const Ramp r = ramp_at(tilt, t);
  if (!r.found) return 0.0;
  const double span = r.b.time - r.a.time, s = (t - r.a.time) / span;
  return (r.b.angle - r.a.angle) * 6.0 * s * (1.0 - s) / span;
}

Mat3 Rotation::orientation(double t) const {
  return turn_about(tilt_axis, angle(t)) * turn_about(spin_axis, spin_rate * t);
}

Vec3 Rotation::angular_velocity(double t) const {
  return angle_rate(t) * (turn_about(spin_axis, spin_rate * t).transpose() * tilt_axis) + spin_rate * spin_axis;
}

namespace {
// Calls f(a, b) for every ramp, each pair of keys in turn from the implicit (0 s, 0 rad) on
// (none before a first key at t = 0).
template <class F>
void each_ramp(const std::vector<TiltKey>& keys, F f) {
  TiltKey before{0.0, 0.0};
  for (const TiltKey& k : keys) {
    if (k.time > before.time) f(before, k);
    before = k;
  }
}

// The largest |Δθ|/Δt^power over the ramps.
double steepest(const std::vector<TiltKey>& keys, int power) {
  double most = 0.0;
  each_ramp(keys, [&](const TiltKey& a, const TiltKey& b) {
    most = std::max(most, std::abs(b.angle - a.angle) / std::pow(b.time - a.time, power));
  });
  return most;
}
}  // namespace

double Rotation::max_rate() const { return std::abs(spin_rate) + 1.5 * steepest(tilt, 1); }

double Rotation::max_angular_acceleration() const {
  return 6.0 * steepest(tilt, 2) + std::abs(spin_rate) * 1.5 * steepest(tilt, 1);
}

double Rotation::moves_until() const {
  if (spin_rate != 0.0) return std::numeric_limits<double>::infinity();
  return tilt.empty() ? 0.0 : tilt.back().time;
}

double Rotation::shortest_ramp() const {
  double shortest = std::numeric_limits<double>::infinity();
  each_ramp(tilt, [&](const TiltKey& a, const TiltKey& b) {
    if (b.angle != a.angle) shortest = std::min(shortest, b.time - a.time);
  });
  return shortest;
}

Mat3 frame_turn(const Rotation& rotation, double t0, double t1) {
  return rotation.orientation(t1).transpose() * rotation.orientation(t0);
}

void validate(const Rotation& r) {
  const auto unit = [](const Vec3& a) { return a.allFinite() && std::abs(a.norm() - 1.0) <= 1e-12; };
  if (!unit(r.spin_axis)) throw Error("the rotation axis must be a finite unit vector");
  if (!unit(r.tilt_axis)) throw Error("the tilt axis must be a finite unit vector");
  if (!r.centre.allFinite()) throw Error("the rotation centre must be finite");
  if (!std::isfinite(r.spin_rate))
    throw Error("rotation rate " + exact(r.spin_rate) + " rad/s is not allowed (allowed: a finite number)");
  double before = -1.0;
  for (std::size_t k = 0; k < r.tilt.size(); ++k) {
    const TiltKey& key = r.tilt[k];
    if (!std::isfinite(key.time) || key.time < 0.0 || !(key.time > before))
      throw Error("tilt key " + std::to_string(k + 1) + " at " + exact(key.time) +
                  " s is not allowed (allowed: times >= 0 s, each later than the one before)");
    if (!std::isfinite(key.angle))
      throw Error("tilt key " + std::to_string(k + 1) + " angle " + exact(key.angle) +
                  " rad is not allowed (allowed: a finite angle)");
    before = key.time;
  }
}

}  // namespace tpms::dem
