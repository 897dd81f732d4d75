// The vibration of the part (vibration.hpp, PHYSICS.md §7): its stroke and acceleration, a
// sphere on a vibrated plane against the 1 g lift-off threshold, and the time-step guard.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "dem/simulation.hpp"
#include "dem/time_step_guard.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

Vibration sweep() {
  Vibration v;
  v.direction = Vec3(1, 2, 2) / 3.0;
  v.amplitude = 40e-6;
  v.frequency = 200.0;
  v.sweep_to = 350.0;
  v.start = 0.01;
  v.stop = 0.0437;  // not a whole cycle: the vibration runs on to the end of the one it is in
  return v;
}

TEST(Vibration, TheAccelerationIsTheSecondDerivativeOfTheStroke) {
  const Vibration v = sweep();
  const double h = 1e-6;
  for (double t = v.start + 1e-4; t < v.end() - 1e-4; t += 7.3e-4) {
    const Vec3 fd = (v.displacement(t + h) - 2.0 * v.displacement(t) + v.displacement(t - h)) / (h * h);
    const double scale = v.amplitude * std::pow(kTwoPi * v.sweep_to, 2);
    EXPECT_NEAR((fd - v.acceleration(t)).norm(), 0.0, 1e-4 * scale) << "t = " << t;
  }
}

TEST(Vibration, TheVelocityIsTheFirstDerivativeOfTheStroke) {
  const Vibration v = sweep();
  const double h = 1e-7;
  for (double t = v.start + 1e-4; t < v.end() - 1e-4; t += 7.3e-4) {
    const Vec3 fd = (v.displacement(t + h) - v.displacement(t - h)) / (2.0 * h);
    EXPECT_NEAR((fd - v.velocity(t)).norm(), 0.0, 1e-6 * v.peak_speed()) << "t = " << t;
  }
  EXPECT_EQ(v.velocity(v.start - 1e-3).norm(), 0.0);
  EXPECT_EQ(v.velocity(v.end() + 1e-3).norm(), 0.0);
}

TEST(Vibration, ItStartsAndEndsAtRestAfterWholeCycles) {
  const Vibration v = sweep();
  const double h = 1e-6;
  const double end = v.end();
  // Whole cycles: f₀τ + ½kτ² is an integer at the end, the first at or after the stop.
  const double tau = end - v.start, cycles = v.frequency * tau + 0.5 * v.sweep_rate() * tau * tau;
  EXPECT_NEAR(cycles, std::round(cycles), 1e-9);
  EXPECT_GE(end, v.stop);
  const double span = v.stop - v.start;
  EXPECT_LT(v.frequency * span + 0.5 * v.sweep_rate() * span * span, std::round(cycles));
  // At rest there: the stroke grows as (Ωh)² within h of either end, not as the u̇h of a part
  // still moving (Ωh = 2e-3 here, so a speed of even 1 % of the peak would show 5 times over).
  const double omega_h = 2 * std::numbers::pi * v.sweep_to * h;
  for (double t : {v.start, end}) {
    EXPECT_LT(v.displacement(t).norm(), 1e-12 * v.amplitude) << "t = " << t;
    EXPECT_LT(v.displacement(t + h).norm(), v.amplitude * omega_h * omega_h) << "t = " << t;
    EXPECT_LT(v.displacement(t - h).norm(), v.amplitude * omega_h * omega_h) << "t = " << t;
  }
  EXPECT_EQ(v.acceleration(v.start - 1e-6).norm(), 0.0);
  EXPECT_EQ(v.acceleration(end + 1e-6).norm(), 0.0);
  // Without a sweep the peak acceleration is A(2πf)², reached at the cycle's start.
  Vibration steady = v;
  steady.sweep_to = steady.frequency;
  EXPECT_NEAR(steady.acceleration(steady.start).norm(), steady.peak_acceleration(), 1e-12 * steady.peak_acceleration());
}

// The largest gap (m) between a sphere and an SDF plane vibrated along z at 60 Hz with the peak
// acceleration gamma (in g), over four cycles after it settled. In the part's frame the sphere
// feels g(1 + gamma·cos φ) downwards: above 1 g it is pulled off the plane for part of a cycle.
double largest_gap(double gamma) {
  SimulationConfig config;
  Vibration& v = config.vibration;
  v.frequency = v.sweep_to = 60.0;
  v.amplitude = gamma * 9.81 / std::pow(kTwoPi * v.frequency, 2);
  v.start = 2e-3;
  v.stop = v.start + 4.0 / v.frequency;
  Simulation sim({{1, Vec3(0, 0, kRadius), kRadius}}, config, {sdf_plane(0.0, 3e-3, 20e-6, 60e-6)});
  sim.step(2000);  // settled on the plane before the vibration starts
  double gap = -1.0;
  while (sim.time() < v.end()) {
    sim.step(10);
    gap = std::max(gap, sim.snapshot().x[0].z() - kRadius);
  }
  return gap;
}

TEST(Vibration, ASphereOnAVibratedPlaneLeavesItOnlyAboveOneG) {
  // The resolution of the test: 0.9 g and 1.1 g. Under 1 g of gravity the sphere sits 6 nm deep;
  // at 1.1 g it flies about 1 µm high for part of each cycle.
  const double below = largest_gap(0.9), above = largest_gap(1.1);
  std::printf("largest gap over four cycles at 60 Hz: 0.9 g %.3g m, 1.1 g %.3g m\n", below, above);
  EXPECT_LT(below, 0.0) << "the sphere left the plane below 1 g";
  EXPECT_GT(above, 0.1e-6) << "the sphere stayed on the plane above 1 g";
}

TEST(Guards, AVibrationTheTimeStepCannotResolveIsRefusedAndOneNearTheLimitWarned) {
  const Material m = paper_material();
  Vibration v;
  v.amplitude = 1e-9;
  v.stop = 1.0;
  std::string warning;
  v.frequency = v.sweep_to = 2e4;  // 50 steps of 1 µs per cycle
  EXPECT_THROW(check_vibration(1e-6, m, kRadius, v, warning), Error);
  v.frequency = v.sweep_to = 6e3;  // 167 steps: warned
  check_vibration(1e-6, m, kRadius, v, warning);
  EXPECT_NE(warning.find("warning"), std::string::npos);
  v.frequency = v.sweep_to = 1e3;  // 1000 steps, slow impacts: quiet
  check_vibration(1e-6, m, kRadius, v, warning);
  EXPECT_EQ(warning, "");
  v.amplitude = 2e-3;  // 12.6 m/s peak: impacts far shorter than 8 steps
  EXPECT_THROW(check_vibration(1e-6, m, kRadius, v, warning), Error);
  // The sweep's top frequency counts, and a Simulation refuses such a vibration when built.
  v.amplitude = 1e-9;
  v.sweep_to = 2e4;
  EXPECT_THROW(check_vibration(1e-6, m, kRadius, v, warning), Error);
  SimulationConfig config;
  config.vibration = v;
  EXPECT_THROW(Simulation({{1, Vec3(0, 0, kRadius), kRadius}}, config), Error);
}

}  // namespace
}  // namespace tpms::dem::test
