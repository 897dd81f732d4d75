// Tangential history and the Coulomb cap (§2): a sliding sphere ends
// rolling at 5/7 of its speed, the incline angles where a block and a sphere start to slide,
// and the history vanishing when a contact opens.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

constexpr double kPi = std::numbers::pi;


TEST(Tangential, SlidingSphereEndsRollingAtFiveSeventhsOfItsSpeed) {
  for (Floor floor : {Floor::SdfPlane, Floor::FrozenSphere}) {
    const double v0 = 0.05;
    SimulationConfig config;
    FloorScene scene = on_floor(floor, {1, Vec3(0, 0, kRadius), kRadius, false, Vec3(v0, 0, 0)});
    Simulation sim(scene.init, config, scene.walls);
    const double slide_time = 2 * v0 / (7 * 0.5 * 9.81);  // μ = 0.5
    sim.step(static_cast<std::int64_t>(3 * slide_time / config.time_step));
    const Snapshot s = sim.snapshot();
    const int k = s.id[0] == 1 ? 0 : 1;
    const double slip = s.v[k].x() - s.omega[k].y() * kRadius;  // contact-point speed
    std::printf("%s: v/v0 = %.6f (5/7 = %.6f), slip %.2e m/s\n", floor_name(floor), s.v[k].x() / v0, 5.0 / 7.0, slip);
    EXPECT_NEAR(s.v[k].x() / v0, 5.0 / 7.0, 0.002) << floor_name(floor);
    EXPECT_LT(std::abs(slip), 1e-3 * v0) << floor_name(floor);
  }
}

// Whether the contact slides on a floor tilted quasi-statically to theta: settled for 3 ms
// on the level floor, gravity tilted to theta over 5 ms (a slow ramp excites no tangential
// oscillation), then the contact point's slip over the next 10 ms (zero while static
// friction holds; it grows as t² once the Coulomb cap is reached).
bool slides_on_incline(Floor floor, double theta, bool block) {
  SimulationConfig config;
  ParticleInit p{1, Vec3(0, 0, kRadius), kRadius};
  p.rotation_locked = block;
  FloorScene scene = on_floor(floor, p);
  Simulation sim(scene.init, config, scene.walls);
  sim.step(3000);
  for (int k = 1; k <= 5000; ++k) {
    const double a = theta * k / 5000.0;
    sim.set_gravity(9.81 * Vec3(std::sin(a), 0, -std::cos(a)));
    sim.step(1);
  }
  const Particles& particles = sim.particles();
  const int i = particles.id[0] == 1 ? 0 : 1;
  double slip = 0;
  for (int k = 0; k < 10000; ++k) {
    sim.step(1);
    // The engine's contact point is R − δ/2 below the centre (LIGGGHTS' lever arm).
    const double overlap = kRadius - particles.x[i].z();
    slip += (particles.v[i].x() - particles.omega[i].y() * (kRadius - 0.5 * overlap)) * 1e-6;
  }
  return std::abs(slip) > 0.05e-6;
}

// Bisection on the angle where the contact starts sliding.
double critical_angle(Floor floor, bool block, double lo, double hi) {
  for (int k = 0; k < 12; ++k) {
    const double mid = 0.5 * (lo + hi);
    (slides_on_incline(floor, mid, block) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Tangential, InclinedBlockSlidesAboveTheCoulombAngle) {
  for (Floor floor : {Floor::SdfPlane, Floor::FrozenSphere}) {
    const double expected = std::atan(0.5);
    const double got = critical_angle(floor, true, 20 * kPi / 180, 35 * kPi / 180);
    std::printf("%s: block slides above %.3f deg, atan(mu) = %.3f deg\n", floor_name(floor), got * 180 / kPi,
                expected * 180 / kPi);
    EXPECT_NEAR(got, expected, 0.02 * kPi / 180) << floor_name(floor);
  }
}

TEST(Tangential, InclinedSphereSlipsAboveTheRollingCoulombAngle) {
  // Rolling needs a friction force 2/7 m g sinθ ≤ μ m g cosθ: tanθ_c = 7μ/2.
  for (Floor floor : {Floor::SdfPlane, Floor::FrozenSphere}) {
    const double expected = std::atan(3.5 * 0.5);
    const double got = critical_angle(floor, false, 50 * kPi / 180, 70 * kPi / 180);
    std::printf("%s: sphere slips above %.3f deg, atan(7 mu / 2) = %.3f deg\n", floor_name(floor), got * 180 / kPi,
                expected * 180 / kPi);
    EXPECT_NEAR(got, expected, 0.02 * kPi / 180) << floor_name(floor);
  }
}

TEST(Tangential, BlockAboveTheAngleSlidesWithCoulombDeceleration) {
  const double theta = 35 * kPi / 180;
  SimulationConfig config;
  config.gravity = 9.81 * Vec3(std::sin(theta), 0, -std::cos(theta));
  ParticleInit p{1, Vec3(0, 0, kRadius), kRadius};
  p.rotation_locked = true;
  FloorScene scene = on_floor(Floor::SdfPlane, p);
  Simulation sim(scene.init, config, scene.walls);
  sim.step(5000);
  const double v1 = sim.snapshot().v[0].x();
  sim.step(10000);
  const double v2 = sim.snapshot().v[0].x();
  const double a = (v2 - v1) / (10000 * config.time_step);
  const double expected = 9.81 * (std::sin(theta) - 0.5 * std::cos(theta));
  std::printf("block at 35 deg: a = %.5f m/s2, g(sin - mu cos) = %.5f\n", a, expected);
  EXPECT_NEAR(a, expected, 0.005 * expected);
}

TEST(Tangential, SphereBelowTheAngleRollsWithFiveSeventhsOfGravity) {
  const double theta = 45 * kPi / 180;
  SimulationConfig config;
  config.gravity = 9.81 * Vec3(std::sin(theta), 0, -std::cos(theta));
  FloorScene scene = on_floor(Floor::SdfPlane, {1, Vec3(0, 0, kRadius), kRadius});
  Simulation sim(scene.init, config, scene.walls);
  sim.step(2000);
  const double v1 = sim.snapshot().v[0].x();
  sim.step(10000);
  const double v2 = sim.snapshot().v[0].x();
  const double a = (v2 - v1) / (10000 * config.time_step);
  const double expected = 5.0 / 7.0 * 9.81 * std::sin(theta);
  std::printf("sphere at 45 deg: a = %.5f m/s2, 5/7 g sin = %.5f\n", a, expected);
  EXPECT_NEAR(a, expected, 0.005 * expected);
}

TEST(Tangential, HistoryVanishesWhenTheContactOpens) {
  // An oblique impact on a frozen sphere builds up ξ, which must be zero once the spheres
  // part even though the pair stays in the neighbour list (within the skin).
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  config.skin = 20e-6;
  const std::vector<ParticleInit> init = {{1, Vec3(0, 0, 2 * kRadius + 0.1e-6), kRadius, false, Vec3(0.02, 0, -0.05)},
                                          {2, Vec3(0, 0, 0), kRadius, true}};
  Simulation sim(init, config);
  double peak = 0;
  bool opened = false;
  for (int k = 0; k < 400 && !opened; ++k) {
    sim.step(1);
    const auto h = sim.pair_history(1, 2);
    ASSERT_TRUE(h.has_value());
    const bool touching = !sim.contacts().empty();
    peak = std::max(peak, h->norm());
    if (peak > 0 && !touching) {
      opened = true;
      EXPECT_EQ(h->norm(), 0.0) << "history survives the opening at step " << sim.step_count();
    }
  }
  EXPECT_TRUE(opened);
  EXPECT_GT(peak, 1e-9) << "the oblique impact built no tangential history";
}

}  // namespace
}  // namespace tpms::dem::test
