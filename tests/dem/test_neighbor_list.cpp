// The Verlet list: every pair within R_i + R_j + skin listed exactly once,
// frozen–frozen pairs never, rebuilt once a particle has moved more than half the skin, and
// the tangential history carried across rebuilds.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

TEST(NeighborList, ListsEveryPairWithinTheSkinOnceAndNoFrozenPair) {
  // 3000 polydisperse spheres (R from 15 to 30 µm), a third of them frozen, packed densely
  // enough that many are within the skin of each other.
  std::mt19937_64 rng(3);
  std::vector<ParticleInit> init;
  const double side = 800e-6;
  for (int k = 0; k < 3000; ++k)
    init.push_back({1000 + 7 * k, side * Vec3(uniform(rng), uniform(rng), uniform(rng)),
                    15e-6 + 15e-6 * uniform(rng), k % 3 == 0});
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  config.max_overlap_fraction = 10;  // random placement overlaps; only the list is tested
  config.threads = 1;
  const Simulation sim(init, config);
  const Particles& p = sim.particles();
  const PairList& list = sim.pairs();

  std::set<std::pair<std::int64_t, std::int64_t>> listed;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const int i = list.first[k], j = list.second[k];
    EXPECT_LT(i, j);
    EXPECT_FALSE(p.is_frozen(i)) << "the first of a pair must be mobile";
    const auto key = std::minmax(p.id[i], p.id[j]);
    EXPECT_TRUE(listed.insert(key).second) << "pair listed twice";
  }
  std::set<std::pair<std::int64_t, std::int64_t>> expected;
  for (std::size_t a = 0; a < init.size(); ++a)
    for (std::size_t b = a + 1; b < init.size(); ++b) {
      if (init[a].frozen && init[b].frozen) continue;
      const double cut = init[a].radius + init[b].radius + config.skin;
      if ((init[a].x - init[b].x).squaredNorm() < cut * cut) expected.insert(std::minmax(init[a].id, init[b].id));
    }
  std::size_t frozen_pairs_in_range = 0;
  for (std::size_t a = 0; a < init.size(); ++a)
    for (std::size_t b = a + 1; b < init.size(); ++b)
      if (init[a].frozen && init[b].frozen &&
          (init[a].x - init[b].x).norm() < init[a].radius + init[b].radius + config.skin)
        ++frozen_pairs_in_range;
  std::printf("%zu pairs listed, %zu expected; %zu frozen-frozen pairs in range, none listed\n",
              listed.size(), expected.size(), frozen_pairs_in_range);
  EXPECT_GT(frozen_pairs_in_range, 100u);
  EXPECT_EQ(listed, expected);
}

// One sphere crossing a field of frozen ones at a constant 0.3 µm per step, touching none.
std::int64_t rebuilds_after(int steps) {
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  config.threads = 1;
  std::vector<ParticleInit> init = {{1, Vec3(0, 0, 0), kRadius, false, Vec3(0.3, 0, 0)}};
  for (int k = 0; k < 10; ++k) init.push_back({10 + k, Vec3(k * 1e-4, 1e-4, 0), kRadius, true});
  Simulation sim(init, config);
  sim.step(steps);
  return sim.neighbor_rebuilds();
}

TEST(NeighborList, RebuildsOnlyWhenAParticleMovedMoreThanHalfTheSkin) {
  // Half the skin is 2.5 µm: 8 steps (2.4 µm) need no rebuild, the 9th (2.7 µm) does, and so
  // on every 9 steps. The first build happens at start.
  EXPECT_EQ(rebuilds_after(8), 1);
  EXPECT_EQ(rebuilds_after(9), 2);
  EXPECT_EQ(rebuilds_after(900), 101);
}

TEST(NeighborList, TangentialHistoryIsCarriedAcrossRebuilds) {
  // A sphere held by static friction on a tilted frozen sphere keeps a loaded spring ξ. A
  // second, far-away sphere flying fast forces a rebuild every few steps; the resting pair
  // must not notice: same ξ, same trajectory, to the bit.
  auto run = [](bool with_flyer, std::int64_t& rebuilds) {
    SimulationConfig config;
    config.gravity = 9.81 * Vec3(std::sin(0.3), 0, -std::cos(0.3));
    config.threads = 1;
    std::vector<ParticleInit> init = {{1, Vec3(0, 0, 0), kRadius, true},
                                      {2, Vec3(0, 0, 2 * kRadius), kRadius}};
    if (with_flyer) init.push_back({3, Vec3(0, 1e-3, 0), kRadius, false, Vec3(0, 0, 2.0)});
    Simulation sim(init, config);
    sim.step(3000);
    rebuilds = sim.neighbor_rebuilds();
    const Snapshot s = sim.snapshot();
    Vec3 x2 = Vec3::Zero();
    for (std::size_t k = 0; k < s.id.size(); ++k)
      if (s.id[k] == 2) x2 = s.x[k];
    return std::make_pair(*sim.pair_history(2, 1), x2);
  };
  std::int64_t quiet_rebuilds, busy_rebuilds;
  const auto quiet = run(false, quiet_rebuilds);
  const auto busy = run(true, busy_rebuilds);
  std::printf("rebuilds: %lld without the flyer, %lld with it; |xi| = %.3e m\n",
              static_cast<long long>(quiet_rebuilds), static_cast<long long>(busy_rebuilds),
              quiet.first.norm());
  EXPECT_GT(busy_rebuilds, 1000);
  EXPECT_GT(quiet.first.norm(), 1e-10) << "the resting contact should carry a loaded spring";
  EXPECT_EQ(quiet.first, busy.first);
  EXPECT_EQ(quiet.second, busy.second);
}

}  // namespace
}  // namespace tpms::dem::test
