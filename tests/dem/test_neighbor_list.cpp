// The Verlet list: every pair within R_i + R_j + skin listed exactly once,
// frozen–frozen pairs never, rebuilt once a particle has moved more than half the skin, and
// the tangential history carried across rebuilds, also when a rebuild writes into the buffers
// of earlier lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

TEST(NeighborList, ListsEveryPairWithinTheSkinOnceAndNoFrozenPair) {
  // 3000 polydisperse spheres (R from 15 to 30 µm), a third of them frozen, packed densely
  // enough that many are within the skin of each other.
  std::mt19937_64 rng(3);
  std::vector<ParticleInit> init;
  const double side = 800e-6;
  for (int k = 0; k < 3000; ++k)
    init.push_back({1000 + 7 * k, side * Vec3(uniform(rng), uniform(rng), uniform(rng)), 15e-6 + 15e-6 * uniform(rng),
                    k % 3 == 0});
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
  std::printf("%zu pairs listed, %zu expected; %zu frozen-frozen pairs in range, none listed\n", listed.size(),
              expected.size(), frozen_pairs_in_range);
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

TEST(NeighborList, RebuildsOnlyWhenTheTwoLargestDisplacementsTogetherExceedTheSkin) {
  // One sphere moves, the others are frozen: the lists hold until it alone has moved a skin
  // (5 µm): 16 steps (4.8 µm) need no rebuild, the 17th (5.1 µm) does, and so on every 17
  // steps. The first build happens at start. (LIGGGHTS' rule, half the skin, rebuilds every 9.)
  EXPECT_EQ(rebuilds_after(16), 1);
  EXPECT_EQ(rebuilds_after(17), 2);
  EXPECT_EQ(rebuilds_after(900), 53);
}

// Spheres flying at each other and into a frozen row at up to 1 m/s, from just beyond the
// list's reach: with the skin of the study the lists expire between contacts, with a skin ten
// times larger they hold far longer; a contact missed by the rule would change the bits.
Snapshot collisions(double skin, std::int64_t& rebuilds) {
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  config.threads = 1;
  config.skin = skin;
  config.reorder_every = 0;  // the same storage order, so the same order of every sum
  const double d = 2 * kRadius;
  std::vector<ParticleInit> init;
  for (int k = 0; k < 8; ++k) init.push_back({100 + k, Vec3(k * 1.001 * d, 0, 0), kRadius, true});
  init.push_back({1, Vec3(0.2 * d, 0, 1.2 * d), kRadius, false, Vec3(0.1, 0, -1.0)});
  init.push_back({2, Vec3(3.1 * d, 0, 1.3 * d), kRadius, false, Vec3(-0.8, 0.05, -0.6)});
  init.push_back({3, Vec3(1.6 * d, 0.02 * d, 2.5 * d), kRadius, false, Vec3(0.05, 0, -0.9)});
  init.push_back({4, Vec3(6.0 * d, 0, 1.2 * d), kRadius, false, Vec3(-0.3, 0, -0.2)});
  Simulation sim(init, config);
  sim.step(400);
  rebuilds = sim.neighbor_rebuilds();
  return sim.snapshot();
}

TEST(NeighborList, TheRebuildRuleMissesNoContact) {
  std::int64_t tight = 0, loose = 0;
  const Snapshot a = collisions(5e-6, tight), b = collisions(50e-6, loose);
  std::printf("rebuilds: %lld with a 5 um skin, %lld with 50 um\n", static_cast<long long>(tight),
              static_cast<long long>(loose));
  EXPECT_GT(tight, 20);
  EXPECT_LT(loose, tight / 4);
  ASSERT_EQ(a.id, b.id);
  double moved = 0;
  for (std::size_t k = 0; k < a.id.size(); ++k) {
    EXPECT_EQ(a.x[k], b.x[k]) << "id " << a.id[k];
    EXPECT_EQ(a.v[k], b.v[k]) << "id " << a.id[k];
    if (!a.frozen[k]) moved = std::max(moved, std::abs(a.v[k].z()));
  }
  EXPECT_LT(moved, 0.99) << "the spheres did not collide";
}

TEST(NeighborList, TangentialHistoryIsCarriedAcrossRebuilds) {
  // A sphere held by static friction on a tilted frozen sphere keeps a loaded spring ξ. A
  // second, far-away sphere flying fast forces a rebuild every few steps; the resting pair
  // must not notice: same ξ, same trajectory, to the bit.
  auto run = [](bool with_flyer, std::int64_t& rebuilds) {
    SimulationConfig config;
    config.gravity = 9.81 * Vec3(std::sin(0.3), 0, -std::cos(0.3));
    config.threads = 1;
    std::vector<ParticleInit> init = {{1, Vec3(0, 0, 0), kRadius, true}, {2, Vec3(0, 0, 2 * kRadius), kRadius}};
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
  std::printf("rebuilds: %lld without the flyer, %lld with it; |xi| = %.3e m\n", static_cast<long long>(quiet_rebuilds),
              static_cast<long long>(busy_rebuilds), quiet.first.norm());
  EXPECT_GT(busy_rebuilds, 1000);
  EXPECT_GT(quiet.first.norm(), 1e-10) << "the resting contact should carry a loaded spring";
  EXPECT_EQ(quiet.first, busy.first);
  EXPECT_EQ(quiet.second, busy.second);
}

TEST(NeighborList, ARebuildIntoReusedBuffersListsAndCarriesAsAFreshBuild) {
  // A rebuild writes the new list into the buffers of the list before last and keeps its
  // scratch (pair_list.hpp). Over rebuilds whose pair count grows and shrinks (the skin
  // changes), one of them after a re-sort of the storage, on one and two threads, each list
  // must equal one built afresh on the same particles, and carry the history of every pair
  // it kept: each pair's ξ is set to a value of its two ids before each rebuild.
  std::mt19937_64 rng(5);
  std::vector<ParticleInit> init;
  const double side = 600e-6;
  for (int k = 0; k < 4000; ++k)
    init.push_back(
        {k, side * Vec3(uniform(rng), uniform(rng), uniform(rng)), 15e-6 + 10e-6 * uniform(rng), k % 5 == 0});
  const double r_max = 25e-6;
  for (const int threads : {1, 2}) {
    Particles p(init, 8000.0);
    PairList list;
    CellGrid grid;
    const double skins[] = {5e-6, 20e-6, 40e-6, 10e-6, 2e-6, 30e-6, 30e-6};
    std::size_t smallest = SIZE_MAX, largest = 0;
    for (int build = 0; build < 7; ++build) {
      std::map<std::pair<std::int64_t, std::int64_t>, Vec3> kept;  // by the ids (first, second)
      for (std::size_t k = 0; k < list.size(); ++k) {
        const std::int64_t a = p.id[list.first[k]], b = p.id[list.second[k]];
        list.shear[k] = Vec3(static_cast<double>(a), static_cast<double>(b), 1.0);
        kept[{a, b}] = list.shear[k];
      }
      std::vector<int> map(p.size());
      std::iota(map.begin(), map.end(), 0);
      if (build == 4) {  // a re-sort: the mobile particles in a new order, the histories follow
        std::vector<int> order(map);
        std::shuffle(order.begin(), order.begin() + p.mobile_count(), rng);
        p.permute(order);
        for (std::size_t k = 0; k < order.size(); ++k) map[order[k]] = static_cast<int>(k);
      }
      for (std::size_t i = 0; i < p.mobile_count(); ++i)
        p.x[i] += 3e-6 * Vec3(uniform(rng) - 0.5, uniform(rng) - 0.5, uniform(rng) - 0.5);
      grid.build(p.x, p.size(), 2 * r_max + skins[build]);
      list.build(p, grid, skins[build], {}, build == 0 ? std::vector<int>{} : map, threads);
      PairList fresh;
      fresh.build(p, grid, skins[build], {}, {}, threads);
      ASSERT_EQ(list.first, fresh.first) << "build " << build << ", " << threads << " threads";
      ASSERT_EQ(list.second, fresh.second);
      ASSERT_EQ(list.row_start, fresh.row_start);
      std::size_t carried = 0;
      for (std::size_t k = 0; k < list.size(); ++k) {
        const std::int64_t a = p.id[list.first[k]], b = p.id[list.second[k]];
        const auto it = kept.find({a, b});
        const auto flipped = kept.find({b, a});  // listed the other way round before the re-sort
        const Vec3 expected = it != kept.end()        ? it->second
                              : flipped != kept.end() ? Vec3(-flipped->second)
                                                      : Vec3::Zero();
        ASSERT_EQ(list.shear[k], expected) << "pair " << a << "-" << b << ", build " << build;
        carried += expected != Vec3::Zero();
      }
      if (build > 0) {
        EXPECT_GT(carried, 0u);
      }
      smallest = std::min(smallest, list.size());
      largest = std::max(largest, list.size());
    }
    std::printf("%d threads: %zu to %zu pairs over the rebuilds\n", threads, smallest, largest);
    EXPECT_GT(largest, 2 * smallest) << "the pair count should grow and shrink";
  }
}

}  // namespace
}  // namespace tpms::dem::test
