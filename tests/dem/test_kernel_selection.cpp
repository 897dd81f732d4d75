// Only what the scene needs runs: the scene's parameters pick one compiled
// kernel, once. The cost of each effect is measured in tools/bench/vs_liggghts.sh.
#include <gtest/gtest.h>

#include "dem/plane_wall.hpp"
#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

std::string kernel_for(double kc, double mu_r, bool walls, CoulombCap cap = CoulombCap::Repulsive) {
  SimulationConfig config;
  config.material = paper_material(kc);
  config.material.rolling_friction = mu_r;
  config.material.coulomb_cap = cap;
  std::vector<std::shared_ptr<const WallField>> w;
  if (walls) w.push_back(std::make_shared<PlaneWall>(Vec3(0, 0, -1), Vec3(0, 0, 1)));
  const Simulation sim({{1, Vec3::Zero(), kRadius}}, config, w);
  return sim.kernel_name();
}

TEST(KernelSelection, TheScenesParametersPickOneOfTheTwelveKernels) {
  EXPECT_EQ(kernel_for(0, 0, false), "hertz/history (particles only)");
  EXPECT_EQ(kernel_for(35e3, 0, false), "hertz/history/sjkr (particles only)");
  EXPECT_EQ(kernel_for(0, 0.1, false), "hertz/history/cdt (particles only)");
  EXPECT_EQ(kernel_for(35e3, 0.1, false), "hertz/history/sjkr/cdt (particles only)");
  EXPECT_EQ(kernel_for(0, 0, true), "hertz/history + wall fields");
  EXPECT_EQ(kernel_for(35e3, 0, true), "hertz/history/sjkr + wall fields");
  EXPECT_EQ(kernel_for(0, 0.1, true), "hertz/history/cdt + wall fields");
  EXPECT_EQ(kernel_for(35e3, 0.1, true), "hertz/history/sjkr/cdt + wall fields");
  const CoulombCap net = CoulombCap::Net;
  EXPECT_EQ(kernel_for(35e3, 0, false, net), "hertz/history/sjkr/net-cap (particles only)");
  EXPECT_EQ(kernel_for(35e3, 0.1, false, net), "hertz/history/sjkr/net-cap/cdt (particles only)");
  EXPECT_EQ(kernel_for(35e3, 0, true, net), "hertz/history/sjkr/net-cap + wall fields");
  EXPECT_EQ(kernel_for(35e3, 0.1, true, net), "hertz/history/sjkr/net-cap/cdt + wall fields");
  // Without cohesion the cap sees the same force either way: the same kernel.
  EXPECT_EQ(kernel_for(0, 0, true, net), "hertz/history + wall fields");
}

// A heap of mobile spheres falling on a layer of frozen ones (touching each other, so the
// frozen pairs do overlap) beside an SDF-like plane wall, after `steps` steps.
Snapshot heap_after(const KernelSwitches& switches, int steps, CoulombCap cap = CoulombCap::Repulsive) {
  SimulationConfig config;
  config.material = paper_material(0.0);
  config.material.coulomb_cap = cap;
  config.switches = switches;
  std::vector<ParticleInit> p;
  std::int64_t id = 1;
  const double d = 2.0 * kRadius;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) p.push_back({id++, Vec3(i * 0.999 * d, j * 0.999 * d, 0.0), kRadius, true});
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        ParticleInit m{id++, Vec3((1.5 + i * 1.2 + 0.1 * k) * d, (1.5 + j * 1.2) * d, (1.2 + 1.1 * k) * d), kRadius};
        m.v = Vec3(0.01 * (i - 3), 0.005 * (j - 2), -0.05);
        p.push_back(m);
      }
  std::vector<std::shared_ptr<const WallField>> w{
      std::make_shared<PlaneWall>(Vec3::Zero(), Vec3(1, 0, 0))};  // the plane x = 0, solid below
  Simulation sim(p, config, w);
  sim.step(steps);
  return sim.snapshot();
}

void expect_same_bits(const Snapshot& a, const Snapshot& b) {
  ASSERT_EQ(a.id, b.id);
  for (std::size_t i = 0; i < a.id.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(a.x[i][d], b.x[i][d]) << "id " << a.id[i];
      EXPECT_EQ(a.v[i][d], b.v[i][d]) << "id " << a.id[i];
      EXPECT_EQ(a.omega[i][d], b.omega[i][d]) << "id " << a.id[i];
    }
  }
}

// The cost-study switches (docs/ACCURACY.md) do work the scene does not need: the cohesion
// kernel with k_c = 0, the rolling kernel with μ_r = 0, frozen pairs evaluated and thrown
// away. Each gives the same bits as the kernel the scene picks by itself.
TEST(KernelSelection, WorkTheSceneDoesNotNeedChangesNoBit) {
  const Snapshot base = heap_after({}, 4000);
  double moved = 0.0;
  for (std::size_t i = 0; i < base.id.size(); ++i) moved = std::max(moved, base.v[i].norm());
  ASSERT_GT(moved, 1e-3);  // the heap is still in motion, with contacts (below)
  expect_same_bits(base, heap_after({.cohesion = true}, 4000));
  expect_same_bits(base, heap_after({.rolling = true}, 4000));
  expect_same_bits(base, heap_after({.frozen_pairs = true}, 4000));
}

// At k_c = 0 the two Coulomb caps see the same force: the SJKR kernel with either cap gives
// the bits of the kernel without cohesion, on pairs and on a wall.
TEST(KernelSelection, AtZeroCohesionBothCapsGiveTheSameBits) {
  const Snapshot base = heap_after({}, 4000);
  expect_same_bits(base, heap_after({.cohesion = true}, 4000, CoulombCap::Net));
  expect_same_bits(base, heap_after({.cohesion = true}, 4000, CoulombCap::Repulsive));
  expect_same_bits(base, heap_after({}, 4000, CoulombCap::Net));
}

TEST(KernelSelection, TheSwitchesPickTheGeneralKernel) {
  SimulationConfig config;
  config.material = paper_material(0.0);
  config.switches = {true, true, true};
  const Simulation sim({{1, Vec3::Zero(), kRadius, true},
                        {2, Vec3(2 * kRadius * 0.999, 0, 0), kRadius, true},
                        {3, Vec3(0, 0, 3 * kRadius), kRadius}},
                       config);
  EXPECT_EQ(sim.kernel_name(), "hertz/history/sjkr/cdt (particles only)");
}

}  // namespace
}  // namespace tpms::dem::test
