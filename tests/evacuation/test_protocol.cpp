// The protocol in the part's frame (PHYSICS.md §7) as the evacuation sets it up: a part built
// with another direction up, or held at a tilt by the station, tilts gravity, and a sphere on
// a floor of the part rolls or slips as theory says, on both wall kinds.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/simulation.hpp"
#include "dem_test_support.hpp"
#include "evacuation/evacuation_setup.hpp"

namespace tpms::evacuation {
namespace {

using dem::test::Floor;
using dem::test::kRadius;

// How the part is tilted: built with another up, or held at a tilt by the station from t = 0.
enum class Tilt { ByUp, ByHeldTilt };
const char* tilt_name(Tilt how) { return how == Tilt::ByUp ? "up" : "held tilt"; }

// The acceleration down the floor of a sphere on a floor of a part tilted by theta about y
// (gravity −g(sin θ, 0, cos θ) in the part), from 2 ms to 12 ms after it was set down.
double acceleration_down_the_floor(Floor floor, double theta, Tilt how) {
  config::SceneConfig c;
  if (how == Tilt::ByUp) {
    c.protocol.up = Vec3(std::sin(theta), 0.0, std::cos(theta));
  } else {
    c.protocol.tilt_axis = Vec3::UnitY();
    c.protocol.tilt = {{0.0, -theta * 180.0 / std::numbers::pi}};
  }
  dem::SimulationConfig config = simulation_config(c, 1);
  config.removal_box.reset();
  const dem::test::FloorScene scene = dem::test::on_floor(floor, {1, Vec3(0, 0, kRadius), kRadius});
  dem::Simulation sim(scene.init, config, scene.walls);
  const auto speed = [&] {
    const dem::Snapshot s = sim.snapshot();
    return s.id[0] == 1 ? -s.v[0].x() : -s.v[1].x();
  };
  sim.step(2000);
  const double v1 = speed();
  sim.step(10000);
  return (speed() - v1) / (10000 * config.time_step);
}

void expect_roll_and_slip(Tilt how) {
  const double g = dem::kGravity, mu = dem::paper_material().friction;
  // Rolling without slip holds while tan θ < 7μ/2 (μ = 0.5: 60.3°).
  for (Floor floor : {Floor::SdfPlane, Floor::FrozenSphere}) {
    const double roll = 20 * std::numbers::pi / 180, slip = 70 * std::numbers::pi / 180;
    const double a_roll = acceleration_down_the_floor(floor, roll, how);
    const double a_slip = acceleration_down_the_floor(floor, slip, how);
    const double want_roll = 5.0 / 7.0 * g * std::sin(roll);
    const double want_slip = g * (std::sin(slip) - mu * std::cos(slip));
    std::printf("%s, %s: 20 deg a = %.5f (5/7 g sin = %.5f), 70 deg a = %.5f (g(sin - mu cos) = %.5f) m/s2\n",
                tilt_name(how), dem::test::floor_name(floor), a_roll, want_roll, a_slip, want_slip);
    EXPECT_NEAR(a_roll, want_roll, 0.005 * want_roll) << dem::test::floor_name(floor);
    EXPECT_NEAR(a_slip, want_slip, 0.005 * want_slip) << dem::test::floor_name(floor);
  }
}

TEST(Protocol, APartTiltedByItsUpRollsASphereAtFiveSeventhsGSinThetaAndSlipsBeyondTheCoulombAngle) {
  expect_roll_and_slip(Tilt::ByUp);
}

TEST(Protocol, APartHeldAtATiltRollsASphereAtFiveSeventhsGSinThetaAndSlipsBeyondTheCoulombAngle) {
  expect_roll_and_slip(Tilt::ByHeldTilt);
}

// Two spheres dropped into the pocket of three frozen ones, once in the tilted part (config a,
// whose up is R's preimage of z) and once with the whole scene turned by R about `centre` under
// the default gravity: the same run up to the rotation (round-off in the sums, which the
// impacts amplify to some 10⁻⁹ of the speeds in 3 ms; spins rotate like velocities).
void expect_same_run_as_the_rotated_scene(const dem::SimulationConfig& a, const Mat3& R, const Vec3& centre) {
  const Vec3 up = R.transpose() * Vec3::UnitZ();
  const double d = 2 * kRadius;
  const Vec3 e1 = up.cross(Vec3(0.3, -0.5, 0.2)).normalized(), e2 = up.cross(e1);
  std::vector<dem::ParticleInit> init;
  for (int k = 0; k < 3; ++k) {  // touching in a triangle, their centres d/√3 from the axis
    const double angle = 2 * std::numbers::pi * k / 3;
    init.push_back({100 + k, d / std::sqrt(3.0) * (std::cos(angle) * e1 + std::sin(angle) * e2), kRadius, true});
  }
  const double seat = d * std::sqrt(2.0 / 3.0);  // the height of a sphere resting in the pocket
  init.push_back({1, (seat + 0.05 * d) * up + 0.02 * d * e1, kRadius});
  init.push_back({2, (seat + 1.2 * d) * up - 0.03 * d * e2, kRadius});
  dem::SimulationConfig b = simulation_config(config::SceneConfig{}, 1);
  b.removal_box.reset();
  std::vector<dem::ParticleInit> rotated = init;
  for (dem::ParticleInit& p : rotated) p.x = centre + R * (p.x - centre);
  dem::Simulation sa(init, a), sb(rotated, b);
  std::size_t touching = 0;  // the most contacts seen at once
  for (int k = 0; k < 30; ++k) {
    sa.step(100);
    sb.step(100);
    touching = std::max(touching, sa.contacts().size());
  }
  const dem::Snapshot ta = sa.snapshot(), tb = sb.snapshot();
  for (std::size_t i = 0; i < ta.id.size(); ++i) {
    const auto j = std::find(tb.id.begin(), tb.id.end(), ta.id[i]) - tb.id.begin();
    EXPECT_LT((centre + R * (ta.x[i] - centre) - tb.x[j]).norm(), 1e-9 * d) << "id " << ta.id[i];
    EXPECT_LT((R * ta.v[i] - tb.v[j]).norm(), 1e-8 * std::max(1e-3, tb.v[j].norm())) << "id " << ta.id[i];
    EXPECT_LT((R * ta.omega[i] - tb.omega[j]).norm(), 1e-8 * std::max(1.0, tb.omega[j].norm())) << "id " << ta.id[i];
  }
  EXPECT_GE(touching, 2u) << "the spheres hardly met the pile: the test would show little";
}

TEST(Protocol, APartBuiltWithAnotherUpRunsAsTheSameSceneRotatedUnderTheStudysGravity) {
  const Vec3 up = Vec3(1, 1, 1).normalized();
  config::SceneConfig tilted;
  tilted.protocol.up = up;
  dem::SimulationConfig a = simulation_config(tilted, 1);
  a.removal_box.reset();
  expect_same_run_as_the_rotated_scene(a, Eigen::Quaterniond::FromTwoVectors(up, Vec3::UnitZ()).toRotationMatrix(),
                                       Vec3::Zero());
}

TEST(Protocol, APartHeldAtATiltRunsAsTheSameSceneRotatedUnderTheStudysGravity) {
  // Held at 35° about [1-10] by the station from t = 0: the part turned by P = Rot(b, 35°)
  // (about the cell centre; the scene is turned about the origin here, which only shifts it
  // under uniform gravity, and keeps its coordinates as small as the part's).
  config::SceneConfig tilted;
  tilted.protocol.tilt_axis = Vec3(1, -1, 0).normalized();
  tilted.protocol.tilt = {{0.0, 35.0}};
  dem::SimulationConfig a = simulation_config(tilted, 1);
  a.removal_box.reset();
  ASSERT_TRUE(a.rotation.active());
  expect_same_run_as_the_rotated_scene(a, a.rotation.orientation(0.0), Vec3::Zero());
}

TEST(Protocol, TheDefaultPartHasTheStudysGravityAndNoVibrationOrRotation) {
  const dem::SimulationConfig config = simulation_config(config::SceneConfig{}, 1);
  EXPECT_EQ(config.gravity, Vec3(0.0, 0.0, -9.81));
  EXPECT_FALSE(std::signbit(config.gravity.x()) || std::signbit(config.gravity.y()));
  EXPECT_FALSE(config.vibration.active());
  EXPECT_FALSE(config.rotation.active());
}

}  // namespace
}  // namespace tpms::evacuation
