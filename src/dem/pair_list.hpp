#pragma once
// The Verlet list (docs/DESIGN.md "Neighbours"): every pair closer than R_i + R_j + skin, stored
// once with first < second (so first is mobile: frozen–frozen pairs are never listed here;
// the cost study lists them apart, frozen_pair_list.hpp), sorted
// by (first, second); the tangential history of each pair lives here and is carried across
// rebuilds.
#include <array>
#include <cstdint>
#include <vector>

#include "common/vec3.hpp"
#include "dem/cell_grid.hpp"
#include "dem/particles.hpp"

namespace tpms::dem {

// The force kernels go through the first particles in blocks, of at most about
// kMaxPairBlock particles, their number a multiple of kBlockMultiple: a pair whose second
// particle lies in the same block adds its share straight to that particle; one reaching into
// a later block is a crossing pair and leaves its share for that block's completion
// (block_pipeline.hpp). Each side of the storage (Particles::side_split) is cut into the same
// number of equal blocks, so no block straddles the two: the blocks depend on the particles
// and their order only, never on the thread count. Large enough that most pairs stay within
// their block; their number a multiple of 4 so that 2 or 4 threads taking them one at a time
// end together (12 blocks for the 45 000-sphere benchmark bed: with 11, one of two threads
// waited about 9 % of each force pass for the other, docs/BENCHMARKS.md "Two threads on the
// dense bed").
inline constexpr int kMaxPairBlock = 4096;
inline constexpr int kBlockMultiple = 4;

class PairList {
 public:
  // old_to_new maps the particle indices of the previous build to the current ones (−1: the
  // particle is gone); the histories of previous pairs follow it. Empty: no previous build.
  // Along a periodic axis a pair is its nearest image (periodic.hpp); the grid is built with the same box.
  void build(const Particles& p, const CellGrid& grid, double skin, const PeriodicBox& periodic,
             const std::vector<int>& old_to_new, int threads);

  std::size_t size() const { return first.size(); }
  // Recomputes row_start, crossing_start and share_slot from first and second, has_history
  // from shear, image_code from the positions, and sizes the force arrays (after build or a
  // restore; force keeps its values if its size is right).
  void index(const Particles& p, const PeriodicBox& periodic, int threads);
  // Pairs [row_start[i], row_start[i+1]) have first == i (i < mobile count).
  std::vector<int> first, second, row_start;
  // Block b holds the first particles [block_start[b], block_start[b+1]); the second side's
  // blocks begin at second_side_block (0: one side).
  std::vector<int> block_start{0};
  int second_side_block = 0;
  int block_count() const { return static_cast<int>(block_start.size()) - 1; }
  // The earlier blocks with pairs into block b, its feeders, in increasing order:
  // feeders[feeder_start[b] .. feeder_start[b+1]). Block b is complete once they and it have
  // their pairs done.
  std::vector<int> feeder_start, feeders;
  std::vector<Vec3> shear;  // ξ, the tangential spring of the pair (PHYSICS.md §2)
  // With periodic axes (periodic.hpp), pair p's relative position is x_first − x_second +
  // image_shift[image_code[p]]: code 0, no shift, for a pair within the box; the whole periods
  // of its nearest image otherwise. Fixed from one rebuild to the next (positions are wrapped
  // only at rebuilds), so the kernel adds a shift instead of rounding, and only the few pairs
  // across a face take it. Empty without periodic axes.
  std::vector<std::uint8_t> image_code;
  std::array<Vec3, 27> image_shift{};
  std::vector<std::uint8_t> row_has_image;  // per first particle: a pair of its row has code ≠ 0
  // 0 only where shear is zero: an open pair's history is cleared without reading it.
  std::vector<std::uint8_t> has_history;
  // The second particle's share of a crossing pair from the last force evaluation, stored
  // apart from the pairs, in the order the second particles' completion adds them: for a
  // mobile j, shares[crossing_start[j] .. crossing_start[j+1]) are those of the crossing
  // pairs with second == j, in increasing pair order. share_slot[p] is crossing pair p's
  // place there (−1 for a pair that does not cross).
  struct Share {
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  };
  std::vector<int> crossing_start, share_slot;
  std::vector<Share> shares;
  // The partners beyond each block, for the kernel to fetch into cache before the block's
  // pairs read them (at the study's scale most lie outside every cache, and a gather meets
  // them one miss at a time): for block b, outside_partners[outside_start[b] ..
  // outside_start[b+1]) are the distinct second particles of its pairs that lie past its last
  // particle (in later blocks, or frozen), in increasing order; outside_share[k] is the first
  // share slot of that partner (crossing_start), −1 for a frozen one.
  std::vector<int> outside_start, outside_partners, outside_share;
  // The contact force on the first particle at the last evaluation that recorded it (the
  // last of every Simulation::step call): what Simulation::contacts() reports.
  std::vector<Vec3> force;

 private:
  // Memory kept from one build to the next: build moves the list it replaces here (its
  // histories are carried from there) and writes the new list into the buffers of the list
  // before, and the search's scratch (positions in cell order, each thread's rows) reuses
  // the last build's. At the study's scale these are about 150 MB, and memory freshly asked
  // of the system costs a page fault per page at its first touch: allocated anew at every
  // build, the copy into the new list alone took a quarter of a rebuild (docs/archive/
  // BENCHMARKS_HISTORY.md, "Rebuilds reuse their memory").
  std::vector<int> spare_second_, spare_row_start_;
  std::vector<Vec3> spare_shear_, cell_x_;
  std::vector<double> cell_r_;
  std::vector<std::vector<int>> part_second_;
  std::vector<std::vector<Vec3>> part_shear_;
};

}  // namespace tpms::dem
