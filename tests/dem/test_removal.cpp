// Removal (PHYSICS.md §5.3): a particle whose centre leaves the box is removed for
// good, counted, and dropped from storage at the next neighbour rebuild.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

TEST(Removal, ParticlesLeavingTheBoxAreCountedAndCompactedAway) {
  // A sparse column of free-falling spheres (no contacts): sphere k starts at height
  // z_k = 100 µm · k and leaves the box (z < 0) once ½ g t² > z_k.
  const double g = 9.81;
  SimulationConfig config;
  config.gravity = Vec3(0, 0, -g);
  config.threads = 1;
  config.removal_box = RemovalBox{Vec3(-1e-3, -1e-3, 0), Vec3(1e-3, 1e-3, 1)};
  std::vector<ParticleInit> init;
  for (int k = 0; k < 60; ++k) init.push_back({100 + k, Vec3(0, 0, 5e-6 + 100e-6 * k), kRadius});
  init.push_back({1, Vec3(5e-4, 0, 0.5), kRadius, true});  // a frozen bystander, never removed
  Simulation sim(init, config);
  for (int ms = 1; ms <= 30; ++ms) {
    sim.step(1000);
    const double t = sim.time();
    std::set<std::int64_t> expected;
    for (const ParticleInit& p : init) {
      if (p.frozen) continue;
      // Velocity Verlet is exact for constant acceleration: z(t) = z0 − g t²/2.
      if (p.x.z() - 0.5 * g * t * t >= 0) expected.insert(p.id);
    }
    const Snapshot s = sim.snapshot();
    std::set<std::int64_t> present;
    for (std::size_t k = 0; k < s.id.size(); ++k)
      if (!s.frozen[k]) present.insert(s.id[k]);
    EXPECT_EQ(present, expected) << "at " << ms << " ms";
    EXPECT_EQ(sim.removed_count(), 60 - static_cast<std::int64_t>(expected.size()));
    EXPECT_EQ(sim.present_mobile_count(), static_cast<std::int64_t>(expected.size()));
    // Storage holds at most the particles flagged since the last rebuild on top of these.
    EXPECT_GE(sim.particles().size(), expected.size() + 1);
  }
  // Fast-falling particles trigger rebuilds, which compact the storage.
  const std::size_t stored_mobile = sim.particles().mobile_count();
  sim.step(200);
  EXPECT_LT(sim.particles().mobile_count(), 60u);
  EXPECT_LE(sim.particles().mobile_count(), stored_mobile);
  EXPECT_EQ(sim.particles().size() - sim.particles().mobile_count(), 1u) << "the frozen one stays";
}

}  // namespace
}  // namespace tpms::dem::test

namespace tpms::dem::test {
namespace {

TEST(Removal, ARunGoesOnAfterEveryParticleHasLeft) {
  // An SDF-walled cell has no frozen particles: once the last sphere leaves, storage is
  // empty and the neighbour rebuild must still work.
  SimulationConfig config;
  config.threads = 1;
  config.removal_box = RemovalBox{Vec3(-1e-3, -1e-3, -1e-3), Vec3(1e-3, 1e-3, 1e-3)};
  Simulation sim({{1, Vec3(0, 0, -0.99e-3), kRadius}}, config);
  sim.step(20000);
  EXPECT_EQ(sim.present_mobile_count(), 0);
  EXPECT_EQ(sim.removed_count(), 1);
  EXPECT_EQ(sim.particles().size(), 0u);
  EXPECT_EQ(sim.step_count(), 20000);
}

}  // namespace
}  // namespace tpms::dem::test
