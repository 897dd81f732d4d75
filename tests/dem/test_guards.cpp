// Guards: Δt against the Rayleigh time, and a non-finite state or an overlap
// beyond the limit stopping the run with a message naming the particle and the step.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "dem/plane_wall.hpp"
#include "dem/simulation.hpp"
#include "dem/time_step_guard.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

const std::vector<ParticleInit> kPair = {{1, Vec3(0, 0, 0), kRadius}, {2, Vec3(0, 0, 3 * kRadius), kRadius}};

TEST(Guards, TimeStepIsCheckedAgainstTheRayleighTime) {
  const Material m = paper_material();
  const double t_r = rayleigh_time(m, kRadius);
  // π R √(ρ/G) / (0.1631 ν + 0.8766) with G = E / 2.6: 7.573 µs for the paper's powder.
  EXPECT_NEAR(t_r, 7.573e-6, 0.001e-6);
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  EXPECT_TRUE(Simulation(kPair, config).warnings().empty()) << "the paper's 1 µs is 0.132 T_R";
  config.time_step = 0.25 * t_r;
  const Simulation warned(kPair, config);
  ASSERT_EQ(warned.warnings().size(), 1u);
  EXPECT_NE(warned.warnings()[0].find("Rayleigh"), std::string::npos);
  config.time_step = 0.31 * t_r;
  const std::string message = error_of([&] { Simulation s(kPair, config); });
  EXPECT_NE(message.find("Rayleigh time"), std::string::npos) << message;
  EXPECT_NE(message.find("limit is 0.30"), std::string::npos) << message;
}

TEST(Guards, AnOverlapBeyondTheLimitStopsTheRunNamingBothParticlesAndTheStep) {
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  // A 10 m/s head-on impact of soft spheres overlaps by far more than half a radius.
  std::vector<ParticleInit> init = kPair;
  init[1].v = Vec3(0, 0, -10.0);
  Simulation sim(init, config);
  const std::string message = error_of([&] { sim.step(100); });
  EXPECT_NE(message.find("particles id 1 and id 2 overlap"), std::string::npos) << message;
  EXPECT_NE(message.find("step "), std::string::npos) << message;
  EXPECT_NE(message.find("max_overlap_fraction"), std::string::npos) << message;
  std::printf("%s\n", message.c_str());
}

TEST(Guards, AnInitialOverlapBeyondTheLimitIsRefused) {
  SimulationConfig config;
  std::vector<ParticleInit> init = kPair;
  init[1].x = Vec3(0, 0, kRadius);  // overlap = R
  const std::string message = error_of([&] { Simulation s(init, config); });
  EXPECT_NE(message.find("step 0"), std::string::npos) << message;
}

TEST(Guards, ANonFiniteStateStopsTheRunNamingTheParticleAndTheStep) {
  // Two spheres at the same place, with the overlap guard switched off: the contact normal is
  // 0/0 and the state turns NaN.
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  config.max_overlap_fraction = std::numeric_limits<double>::infinity();
  std::vector<ParticleInit> init = kPair;
  init[1].x = init[0].x;
  Simulation sim(init, config);
  const std::string message = error_of([&] { sim.step(10); });
  EXPECT_NE(message.find("step 1: particle id"), std::string::npos) << message;
  EXPECT_NE(message.find("non-finite"), std::string::npos) << message;
  std::printf("%s\n", message.c_str());
}

TEST(Guards, AWallBandNarrowerThanRadiusPlusSkinIsRefused) {
  SimulationConfig config;
  const std::string message = error_of([&] { Simulation s(kPair, config, {sdf_plane(0.0, 200e-6, 5e-6, 20e-6)}); });
  EXPECT_NE(message.find("wider band"), std::string::npos) << message;
}

TEST(Guards, AParticleDeepInsideAWallIsRefusedByName) {
  SimulationConfig config;
  std::vector<ParticleInit> init = {{5, Vec3(0, 0, -150e-6), kRadius}};
  const std::string message = error_of([&] { Simulation s(init, config, {sdf_plane(0.0, 400e-6, 5e-6, 60e-6)}); });
  EXPECT_NE(message.find("particle id 5 has its centre inside a wall"), std::string::npos) << message;
}

TEST(Guards, InvalidMaterialsAreRefusedWithTheParameterNamed) {
  SimulationConfig config;
  config.material.restitution = 0;
  EXPECT_NE(error_of([&] { Simulation s(kPair, config); }).find("restitution"), std::string::npos);
  config.material = paper_material();
  config.material.poisson_ratio = 0.5;
  EXPECT_NE(error_of([&] { Simulation s(kPair, config); }).find("Poisson"), std::string::npos);
  std::vector<ParticleInit> twice = kPair;
  twice[1].id = 1;
  EXPECT_NE(error_of([&] { Simulation s(twice, SimulationConfig{}); }).find("id 1 is repeated"), std::string::npos);
}

}  // namespace
}  // namespace tpms::dem::test
