// The storage's two sides (spatial_order.hpp): right after a re-sort no pair joins the two
// sides except through the separator, one layer of cells across the bed and not across
// gravity; the force kernel's blocks never straddle the sides and know every earlier block
// with pairs into them (pair_list.hpp); compaction keeps the sides.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

TEST(StorageSides, OnlyTheSeparatorHasPairsIntoTheSecondSide) {
  // 10 000 spheres (R from 20 to 30 µm) in a box 1.5 mm wide along x, 1 mm along y and 3 mm
  // tall: the separator goes across x, the longest extent not along gravity.
  std::mt19937_64 rng(7);
  std::vector<ParticleInit> init;
  for (int k = 0; k < 10000; ++k)
    init.push_back(
        {k + 1, Vec3(1.5e-3 * uniform(rng), 1e-3 * uniform(rng), 3e-3 * uniform(rng)), 20e-6 + 10e-6 * uniform(rng)});
  SimulationConfig config;
  config.max_overlap_fraction = 10;  // random placement overlaps; only the order is tested
  config.threads = 1;
  const Simulation sim(init, config);
  const Particles& p = sim.particles();
  const PairList& list = sim.pairs();
  const int n = static_cast<int>(p.mobile_count()), split = static_cast<int>(p.side_split);
  ASSERT_GT(split, 0);
  EXPECT_GT(split, 0.4 * n);
  EXPECT_LT(split, 0.6 * n);

  // The first particles of the pairs into the second side: few, in one layer of cells
  // across x. Cells are 2 R_max + skin wide, or wider where the box would need more than
  // 2n + 64 of them (CellGrid::build): about 18 000 of the 20 064 allowed here.
  const double layer = 1.1 * (2 * 30e-6 + config.skin);
  double lo = 1.0, hi = -1.0;
  int joining = 0;
  std::vector<char> joins(n, 0);
  for (std::size_t k = 0; k < list.size(); ++k)
    if (list.first[k] < split && list.second[k] >= split && !joins[list.first[k]]) {
      joins[list.first[k]] = 1;
      ++joining;
      lo = std::min(lo, p.x[list.first[k]].x());
      hi = std::max(hi, p.x[list.first[k]].x());
    }
  EXPECT_GT(joining, 0);
  EXPECT_LT(joining, 0.15 * split);
  EXPECT_LE(hi - lo, layer);
  // ...and they come first: the first side's particles up to the last of them, the
  // separator, are one layer too.
  int separator_end = 0;
  for (int i = 0; i < n; ++i)
    if (joins[i]) separator_end = i + 1;
  double s_lo = 1.0, s_hi = -1.0;
  for (int i = 0; i < separator_end; ++i) s_lo = std::min(s_lo, p.x[i].x()), s_hi = std::max(s_hi, p.x[i].x());
  EXPECT_LE(s_hi - s_lo, layer);
  EXPECT_LT(separator_end, 0.2 * split);

  // The blocks: none straddles the sides; each block's feeders are exactly the earlier
  // blocks with a pair into it.
  const int n_blocks = list.block_count();
  EXPECT_EQ(n_blocks % kBlockMultiple, 0);
  ASSERT_GT(list.second_side_block, 0);
  EXPECT_EQ(list.block_start[list.second_side_block], split);
  EXPECT_EQ(list.block_start[n_blocks], n);
  std::vector<int> block_of(n);
  for (int b = 0; b < n_blocks; ++b)
    for (int i = list.block_start[b]; i < list.block_start[b + 1]; ++i) block_of[i] = b;
  std::vector<std::vector<int>> feeds(n_blocks);
  for (std::size_t k = 0; k < list.size(); ++k) {
    const int a = block_of[list.first[k]];
    if (list.second[k] < n && block_of[list.second[k]] != a) feeds[block_of[list.second[k]]].push_back(a);
  }
  for (int b = 0; b < n_blocks; ++b) {
    std::sort(feeds[b].begin(), feeds[b].end());
    feeds[b].erase(std::unique(feeds[b].begin(), feeds[b].end()), feeds[b].end());
    const std::vector<int> listed(list.feeders.begin() + list.feeder_start[b],
                                  list.feeders.begin() + list.feeder_start[b + 1]);
    EXPECT_EQ(listed, feeds[b]) << "block " << b;
  }
}

TEST(StorageSides, CompactionKeepsTheSidesAndDropsAnEmptiedOne) {
  std::vector<ParticleInit> init;
  for (int k = 0; k < 10; ++k) init.push_back({k + 1, Vec3(k * 1e-4, 0, 0), 2e-5, k >= 8});
  Particles p(init, 8000.0);
  p.side_split = 5;
  std::vector<std::uint8_t> keep(10, 1);
  keep[1] = keep[3] = keep[6] = 0;
  p.compact(keep);
  EXPECT_EQ(p.mobile_count(), 5u);
  EXPECT_EQ(p.side_split, 3u);  // 0, 2, 4 before it; 5, 7 after
  Particles q = p;
  keep.assign(p.size(), 1);
  keep[0] = keep[1] = keep[2] = 0;  // the first side drains
  p.compact(keep);
  EXPECT_EQ(p.side_split, 0u);
  keep.assign(q.size(), 1);
  keep[3] = keep[4] = 0;  // the second side drains
  q.compact(keep);
  EXPECT_EQ(q.mobile_count(), 3u);
  EXPECT_EQ(q.side_split, 0u);
}

}  // namespace
}  // namespace tpms::dem::test
