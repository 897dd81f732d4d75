// Hard cases, at the engine: each ends finite and correct, or is refused with a
// message naming what is wrong. The shell cases (a real TPMS wall, 10 m/s and 1 m/s impacts,
// the SDF's zero level, band edge and clip edge) are in tests/evacuation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "common/error.hpp"
#include "dem/plane_wall.hpp"
#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

constexpr double kD = 2.0 * kRadius;

std::vector<std::shared_ptr<const WallField>> open_box(double lx, double ly) {
  return {std::make_shared<PlaneWall>(Vec3::Zero(), Vec3(0, 0, 1)),
          std::make_shared<PlaneWall>(Vec3::Zero(), Vec3(1, 0, 0)),
          std::make_shared<PlaneWall>(Vec3::Zero(), Vec3(0, 1, 0)),
          std::make_shared<PlaneWall>(Vec3(lx, 0, 0), Vec3(-1, 0, 0)),
          std::make_shared<PlaneWall>(Vec3(0, ly, 0), Vec3(0, -1, 0))};
}

double deepest_overlap(const Simulation& sim) {
  double deepest = 0.0;
  for (const Contact& c : sim.contacts()) deepest = std::max(deepest, c.overlap);
  return deepest;
}

// The strongest cohesion of the study, k_c = 45 kJ/m³ (F/F_g ≈ 317, PHYSICS.md §2), on a bed of
// 150 spheres stacked in a box of plane walls: it settles, then rests for 10⁶ steps with no
// energy growth, no NaN and its overlaps bounded.
TEST(HardCases, AStronglyCohesiveBedRestsForAMillionStepsWithoutEnergyGrowth) {
  SimulationConfig config;
  config.material = paper_material(45e3);
  config.threads = 1;
  std::vector<ParticleInit> init;
  std::int64_t id = 1;
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j)
        init.push_back(
            {id++, Vec3(kRadius + (i + 0.02 * k) * kD, kRadius + j * kD, kRadius + k * 1.001 * kD), kRadius});
  const double lx = 5.1 * kD, ly = 5.0 * kD;
  Simulation sim(init, config, open_box(lx, ly));
  sim.step(100000);
  const double settled = sim.kinetic_energy();
  const double scale = sphere_mass(kRadius) * 9.81 * kD;  // one sphere lifted by d_p
  double peak = 0.0, deepest = 0.0;
  for (int k = 0; k < 90; ++k) {
    sim.step(10000);
    peak = std::max(peak, sim.kinetic_energy());
    deepest = std::max(deepest, deepest_overlap(sim));
  }
  std::printf(
      "after settling KE = %.3g m g d_p; over the next 9e5 steps peak KE = %.3g m g d_p, "
      "deepest overlap %.4f d_p, %zu contacts\n",
      settled / scale, peak / scale, deepest / kD, sim.contacts().size());
  EXPECT_EQ(sim.present_mobile_count(), 150);
  // No growth. What stays is the spin of a few spheres about their contact normals, which
  // no torque of the law resists (μ_r = 0): constant but for round-off, which drifts it by
  // under 1e-9 of itself over the 9e5 steps, up or down with the order of the force sums.
  std::printf("peak / settled - 1 = %.3g\n", peak / settled - 1);
  EXPECT_LE(peak, settled * (1 + 1e-8) + 1e-12 * scale);
  EXPECT_LT(peak, 1e-4 * scale);  // at rest (a few spheres spin on their contacts)
  // The PHYSICS.md §2 cohesive equilibrium plus the weight of five spheres above stays well
  // below 1 % of d_p; 0.02 d_p bounds it.
  EXPECT_LT(deepest, 0.02 * kD);
  EXPECT_EQ(sim.step_count(), 1000000);
}

TEST(HardCases, CoincidentCentresAreRefusedNamingBothParticles) {
  for (Precision precision : {Precision::Double, Precision::Mixed}) {
    SimulationConfig config;
    config.precision = precision;
    const std::string message = error_of([&] {
      Simulation s({{7, Vec3(1e-4, 0, 0), kRadius}, {8, Vec3(1e-4, 0, 0), kRadius}}, config);
    });
    std::printf("%s: %s\n", precision_name(precision).c_str(), message.c_str());
    EXPECT_NE(message.find("step 0: particles id 7 and id 8 overlap"), std::string::npos) << message;
  }
}

// A sphere shot at 10 m/s onto a frozen one, in both precisions: with the study's soft
// modulus the overlap passes half a radius, and the run is stopped by the overlap guard in
// the same step, naming the pair, whichever precision its law ran in.
TEST(HardCases, ATenMetrePerSecondImpactIsStoppedByTheOverlapGuardInBothPrecisions) {
  std::string messages[2];
  for (Precision precision : {Precision::Double, Precision::Mixed}) {
    SimulationConfig config;
    config.precision = precision;
    config.gravity = Vec3::Zero();
    config.threads = 1;
    ParticleInit shot{1, Vec3(0, 0, 1.01 * kD), kRadius};
    shot.v = Vec3(0, 0, -10);
    messages[static_cast<int>(precision)] = error_of([&] {
      Simulation s({shot, {2, Vec3::Zero(), kRadius, true}}, config);
      s.step(2000);
    });
    std::printf("%s: %s\n", precision_name(precision).c_str(), messages[static_cast<int>(precision)].c_str());
  }
  EXPECT_NE(messages[0].find("particles id 1 and id 2 overlap"), std::string::npos) << messages[0];
  EXPECT_EQ(messages[0], messages[1]);
}

// A bed made with 20 % overlaps (every neighbour of a cubic lattice at 0.8 d_p): within the
// overlap guard, so it runs; the stored Hertz energy blows it apart, and it ends finite with
// less kinetic energy than was stored (the law only dissipates).
void expect_overlapped_bed_expands(Precision precision) {
  SimulationConfig config;
  config.precision = precision;
  config.gravity = Vec3::Zero();
  config.threads = 1;
  std::vector<ParticleInit> init;
  std::int64_t id = 1;
  const double a = 0.8 * kD;
  int contacts = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) {
        init.push_back({id++, Vec3(i, j, k) * a, kRadius});
        contacts += (i < 7) + (j < 7) + (k < 7);
      }
  const Material m = config.material;
  const double e_star = effective_modulus(m), overlap = kD - a;
  const double stored = contacts * 8.0 / 15.0 * e_star * std::sqrt(kRadius / 2) * std::pow(overlap, 2.5);
  Simulation sim(init, config);
  sim.step(20000);
  const double ke = sim.kinetic_energy();
  std::printf(
      "%s: stored Hertz energy %.4g J in %d contacts; kinetic energy after 20000 steps %.4g J (%.1f %%), "
      "deepest overlap left %.3g d_p\n",
      precision_name(precision).c_str(), stored, contacts, ke, 100 * ke / stored, deepest_overlap(sim) / kD);
  EXPECT_TRUE(std::isfinite(ke));
  EXPECT_GT(ke, 0.05 * stored);
  EXPECT_LT(ke, stored);
  EXPECT_LT(deepest_overlap(sim), 0.01 * kD);
}

TEST(HardCases, ABedWithTwentyPercentOverlapsExpandsAndEndsFiniteWithLessEnergyThanStored) {
  expect_overlapped_bed_expands(Precision::Double);
  expect_overlapped_bed_expands(Precision::Mixed);
}

// A wall that makes energy: its distance jumps by 0.4 R where a sphere would touch it (as a
// broken SDF grid might), so every contact starts 0.4 R deep and the sphere leaves faster
// than it came (0.1 m/s in, about 2 m/s out). The run is stopped, naming the particle, once
// it moves faster than the scene's energy allows (runaway_guard.hpp).
class EnergyMakingWall final : public WallField {
 public:
  std::unique_ptr<WallSampler> sampler() const override {
    struct Jump final : WallSampler {
      WallSample sample(const Vec3& x) override {
        const double z = x.z() < kRadius ? x.z() - 0.4 * kRadius : x.z();
        return {z, Vec3(0, 0, 1), true};
      }
    };
    return std::make_unique<Jump>();
  }
  double reach() const override { return 1.0; }
  std::string description() const override { return "a floor whose distance jumps by 0.4 R"; }
};

TEST(HardCases, ARunWhoseKineticEnergyGrowsIsStoppedWithAMessage) {
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  ParticleInit p{3, Vec3(0, 0, 1.5 * kRadius), kRadius};
  p.v = Vec3(0, 0, -0.1);
  Simulation sim({p}, config, {std::make_shared<EnergyMakingWall>()});
  const std::string message = error_of([&] { sim.step(200000); });
  std::printf("%s\n", message.c_str());
  EXPECT_NE(message.find("particle id 3 moves at"), std::string::npos) << message;
  EXPECT_NE(message.find("energy is growing"), std::string::npos) << message;
  EXPECT_LT(sim.step_count(), 200000);
}

TEST(HardCases, AStableRunIsNeverStoppedByTheRunawayGuard) {
  // The guard's bound leaves room: a sphere dropped from the top of its box onto a plane
  // bounces, however often, without tripping it.
  SimulationConfig config;
  config.removal_box = RemovalBox{Vec3(-1e-3, -1e-3, -1e-4), Vec3(1e-3, 1e-3, 2e-3)};
  Simulation sim({{3, Vec3(0, 0, 1.9e-3), kRadius}}, config,
                 {std::make_shared<PlaneWall>(Vec3::Zero(), Vec3(0, 0, 1))});
  EXPECT_NO_THROW(sim.step(100000));
  EXPECT_LT(sim.particles().x[0].z(), 1.9e-3);
}

}  // namespace
}  // namespace tpms::dem::test
