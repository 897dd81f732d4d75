// The rotation of the part (rotation.hpp, PHYSICS.md §7): the tilt ramps and the angular
// velocity, a free sphere in a spinning and tilting part against its straight lab path, and
// the time-step guard.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "dem/simulation.hpp"
#include "dem/time_step_guard.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// A two-axis programme: 600 rpm about a skew axis of the part, and the station tilting it
// about x to 60° from 20 ms to 50 ms, back to 10° by 90 ms, held after.
Rotation programme() {
  Rotation r;
  r.centre = Vec3(0.4e-3, -0.2e-3, 0.7e-3);
  r.spin_axis = Vec3(1, 2, 2) / 3.0;
  r.spin_rate = 600.0 * 2.0 * std::numbers::pi / 60.0;
  r.tilt_axis = Vec3(1, 0, 0);
  r.tilt = {{0.02, 0.0}, {0.05, 60 * kDegree}, {0.09, 10 * kDegree}};
  return r;
}

TEST(Rotation, TheTiltRampsSmoothlyBetweenItsKeysAndHoldsAfterTheLast) {
  Rotation r = programme();
  EXPECT_EQ(r.angle(0.0), 0.0);
  EXPECT_EQ(r.angle(0.02), 0.0);
  EXPECT_NEAR(r.angle(0.035), 30 * kDegree, 1e-15);  // the middle of a ramp
  EXPECT_NEAR(r.angle(0.05), 60 * kDegree, 1e-15);
  EXPECT_NEAR(r.angle(0.2), 10 * kDegree, 1e-15);
  for (double t : {0.0, 0.02, 0.05, 0.09, 0.1}) EXPECT_NEAR(r.angle_rate(t), 0.0, 1e-12) << t;
  EXPECT_NEAR(r.angle_rate(0.035), 1.5 * 60 * kDegree / 0.03, 1e-9);  // the peak of a ramp
  // A first key later than 0 ramps from 0 rad at t = 0; one at 0 holds its angle from the start.
  r.tilt = {{0.01, 20 * kDegree}};
  EXPECT_NEAR(r.angle(0.005), 10 * kDegree, 1e-15);
  r.tilt = {{0.0, 20 * kDegree}};
  EXPECT_EQ(r.angle(0.005), 20 * kDegree);
  EXPECT_EQ(r.angle_rate(0.005), 0.0);
}

TEST(Rotation, TheAngularVelocityIsThatOfTheOrientation) {
  // [Ω]× = Pᵀ dP/dt, the derivative by central differences.
  const Rotation r = programme();
  const double h = 1e-7;
  for (double t : {0.003, 0.027, 0.041, 0.066, 0.12}) {
    const Mat3 skew = r.orientation(t).transpose() * (r.orientation(t + h) - r.orientation(t - h)) / (2 * h);
    const Vec3 fd(skew(2, 1), skew(0, 2), skew(1, 0));
    EXPECT_LT((fd - r.angular_velocity(t)).norm(), 1e-6 * r.angular_velocity(t).norm()) << t;
    EXPECT_LE(r.angular_velocity(t).norm(), r.max_rate() * (1 + 1e-12)) << t;
  }
  EXPECT_NEAR(r.max_rate(), 62.83185307179586 + 1.5 * 60 * kDegree / 0.03, 1e-9);
  EXPECT_EQ(r.moves_until(), INFINITY);
  Rotation tilt_only = r;
  tilt_only.spin_rate = 0.0;
  EXPECT_EQ(tilt_only.moves_until(), 0.09);
}

// A sphere alone, started at x0 with velocity v0 relative to the part, in a part under the
// programme above: in the lab (x_lab = c + P(t)(x − c)) it must move as under gravity alone,
// x0 + w0 t + ½ g t², w0 = v0 + Ω(0) × (x0 − c) its lab velocity, and keep its lab spin.
void expect_lab_path(const Vec3& gravity) {
  const Rotation r = programme();
  SimulationConfig config;
  config.gravity = gravity;
  config.rotation = r;
  const Vec3 x0 = r.centre + Vec3(0.4e-3, 0.1e-3, 0.2e-3), v0(0.01, -0.02, 0.005), spin0(30, -10, 5);
  ParticleInit p{1, x0, kRadius};
  p.v = v0;
  p.omega = spin0;
  Simulation sim({p}, config);
  const Vec3 w0 = v0 + r.angular_velocity(0.0).cross(x0 - r.centre);
  const Vec3 spin_lab = spin0 + r.angular_velocity(0.0);
  double worst_x = 0.0, worst_v = 0.0, worst_spin = 0.0;
  for (int k = 0; k < 20; ++k) {  // 0.1 s: one revolution, in 20 looks
    sim.step(5000);
    const double t = sim.time();
    const Mat3 P = r.orientation(t);
    const Snapshot s = sim.snapshot();
    const Vec3 x_lab = r.centre + P * (s.x[0] - r.centre);
    const Vec3 v_lab = P * (s.v[0] + r.angular_velocity(t).cross(s.x[0] - r.centre));
    const Vec3 w_lab = P * (s.omega[0] + r.angular_velocity(t));
    worst_x = std::max(worst_x, (x_lab - (x0 + w0 * t + 0.5 * gravity * t * t)).norm());
    worst_v = std::max(worst_v, (v_lab - (w0 + gravity * t)).norm());
    worst_spin = std::max(worst_spin, (w_lab - spin_lab).norm());
  }
  const double travel = (w0 * 0.1 + 0.5 * gravity * 0.01).norm(), speed = (w0 + gravity * 0.1).norm();
  std::printf(
      "gravity %.3g: largest lab error of the position %.3g m (travel %.3g m), velocity %.3g m/s "
      "(of %.3g), spin %.3g rad/s (of %.3g)\n",
      gravity.norm(), worst_x, travel, worst_v, speed, worst_spin, spin_lab.norm());
  // Round-off: 10⁵ steps of relative error ~10⁻¹⁶ each. A scheme that added the inertial forces
  // to velocity Verlet would be off by (|Ω|Δt)² ≈ 4·10⁻⁹ per step.
  EXPECT_LT(worst_x, 1e-10 * travel);
  EXPECT_LT(worst_v, 1e-10 * speed);
  EXPECT_LT(worst_spin, 1e-10 * spin_lab.norm());
}

TEST(Rotation, AFreeSphereInASpinningTiltingPartFollowsAStraightLineInTheLab) { expect_lab_path(Vec3::Zero()); }

TEST(Rotation, AFreeSphereInASpinningTiltingPartFallsOnItsLabParabola) { expect_lab_path(Vec3(0.0, 0.0, -9.81)); }

TEST(Rotation, TheTimeStepGuardRefusesTiltRampsAndWallSpeedsItCannotResolve) {
  const Material m = paper_material();
  std::string warning;
  Rotation r = programme();
  check_rotation(1e-6, m, kRadius, r, 2e-3, warning);
  EXPECT_TRUE(warning.empty()) << warning;
  r.tilt = {{50e-6, 1 * kDegree}};  // a ramp of 50 steps
  EXPECT_THROW(check_rotation(1e-6, m, kRadius, r, 2e-3, warning), Error);
  r.tilt = {{150e-6, 1 * kDegree}};  // 150 steps: allowed, with a warning
  check_rotation(1e-6, m, kRadius, r, 2e-3, warning);
  EXPECT_NE(warning.find("150 steps"), std::string::npos) << warning;
  r.tilt.clear();
  r.spin_rate = 1e5;  // walls 2 mm out at 200 m/s
  EXPECT_THROW(check_rotation(1e-6, m, kRadius, r, 2e-3, warning), Error);
}

TEST(Rotation, BadProgrammesAreRefused) {
  Rotation r = programme();
  EXPECT_NO_THROW(validate(r));
  r.tilt = {{0.02, 0.0}, {0.02, 1.0}};
  EXPECT_THROW(validate(r), Error);
  r.tilt = {{-0.01, 0.0}};
  EXPECT_THROW(validate(r), Error);
  r = programme();
  r.spin_axis = Vec3(1, 1, 0);
  EXPECT_THROW(validate(r), Error);
  r = programme();
  r.spin_rate = NAN;
  EXPECT_THROW(validate(r), Error);
}

}  // namespace
}  // namespace tpms::dem::test
