// The protocol in the part's frame (PHYSICS.md §7) as the evacuation sets it up: a part built
// with another direction up tilts gravity, and a sphere on a floor of the part rolls or slips
// as theory says, on both wall kinds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/simulation.hpp"
#include "dem_test_support.hpp"
#include "evacuation/evacuation_setup.hpp"

namespace tpms::evacuation {
namespace {

using dem::test::Floor;
using dem::test::kRadius;

// The acceleration down the floor of a sphere on a floor of a part whose up is tilted by theta
// about y (gravity −g(sin θ, 0, cos θ)), from 2 ms to 12 ms after it was set down.
double acceleration_down_the_floor(Floor floor, double theta) {
  packing::SceneConfig c;
  c.protocol.up = Vec3(std::sin(theta), 0.0, std::cos(theta));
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

TEST(Protocol, APartTiltedByItsUpRollsASphereAtFiveSeventhsGSinThetaAndSlipsBeyondTheCoulombAngle) {
  const double g = dem::kGravity, mu = dem::paper_material().friction;
  // Rolling without slip holds while tan θ < 7μ/2 (μ = 0.5: 60.3°).
  for (Floor floor : {Floor::SdfPlane, Floor::FrozenSphere}) {
    const double roll = 20 * std::numbers::pi / 180, slip = 70 * std::numbers::pi / 180;
    const double a_roll = acceleration_down_the_floor(floor, roll);
    const double a_slip = acceleration_down_the_floor(floor, slip);
    const double want_roll = 5.0 / 7.0 * g * std::sin(roll);
    const double want_slip = g * (std::sin(slip) - mu * std::cos(slip));
    std::printf("%s: 20 deg a = %.5f (5/7 g sin = %.5f), 70 deg a = %.5f (g(sin - mu cos) = %.5f) m/s2\n",
                dem::test::floor_name(floor), a_roll, want_roll, a_slip, want_slip);
    EXPECT_NEAR(a_roll, want_roll, 0.005 * want_roll) << dem::test::floor_name(floor);
    EXPECT_NEAR(a_slip, want_slip, 0.005 * want_slip) << dem::test::floor_name(floor);
  }
}

TEST(Protocol, TheDefaultPartHasTheStudysGravityAndNoVibration) {
  const dem::SimulationConfig config = simulation_config(packing::SceneConfig{}, 1);
  EXPECT_EQ(config.gravity, Vec3(0.0, 0.0, -9.81));
  EXPECT_FALSE(std::signbit(config.gravity.x()) || std::signbit(config.gravity.y()));
  EXPECT_FALSE(config.vibration.active());
}

}  // namespace
}  // namespace tpms::evacuation
