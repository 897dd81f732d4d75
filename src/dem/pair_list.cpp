#include "dem/pair_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "common/buckets.hpp"
#include "dem/engine_state.hpp"

namespace tpms::dem {

namespace {
// Histories of the previous list keyed by current indices: bucket[a] holds (b, ξ) for a < b.
struct CarriedHistory {
  std::vector<int> start, partner;
  std::vector<Vec3> shear;

  void build(const PairList& old, const std::vector<int>& map, int n_mobile) {
    start.assign(n_mobile + 1, 0);
    partner.clear();
    shear.clear();
    if (map.empty()) return;
    struct Entry {
      int a, b;
      Vec3 s;
    };
    std::vector<Entry> kept;
    for (std::size_t p = 0; p < old.size(); ++p) {
      if (old.shear[p].isZero(0.0)) continue;  // open contacts have no history (PHYSICS.md §2)
      int a = map[old.first[p]], b = map[old.second[p]];
      if (a < 0 || b < 0) continue;
      Vec3 s = old.shear[p];
      if (a > b) {
        std::swap(a, b);
        s = -s;  // ξ is the displacement of first relative to second
      }
      if (a >= n_mobile) continue;
      kept.push_back({a, b, s});
    }
    Buckets by_first = bucket_by(n_mobile, kept.size(), [&](std::size_t k) { return kept[k].a; });
    start = std::move(by_first.start);
    partner.resize(kept.size());
    shear.resize(kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k) {
      partner[k] = kept[by_first.items[k]].b;
      shear[k] = kept[by_first.items[k]].s;
    }
  }

  Vec3 find(int a, int b) const {
    for (int k = start[a]; k < start[a + 1]; ++k)
      if (partner[k] == b) return shear[k];
    return Vec3::Zero();
  }
};
}  // namespace

namespace {
// v sized n, its elements to be overwritten: a reused buffer too small is replaced by one
// with an eighth of room, not grown by resize (which doubles it and copies what it held).
template <class T>
void fit(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) {
    v.clear();
    v.reserve(n + n / 8);
  }
  v.resize(n);
}

// Whether old_to_new keeps the order of the particles it keeps (no storage re-sort since the
// last build, only removals): then every old row maps to one new row, still sorted.
bool keeps_order(const std::vector<int>& old_to_new) {
  int last = -1;
  for (const int m : old_to_new) {
    if (m < 0) continue;
    if (m <= last) return false;
    last = m;
  }
  return true;
}
}  // namespace

void PairList::build(const Particles& p, const CellGrid& grid, double skin, const PeriodicBox& periodic,
                     const std::vector<int>& old_to_new, int threads) {
  const int n_mobile = static_cast<int>(p.mobile_count());
  // The previous list's histories: read row by row in step with the new rows when the order
  // is kept (the common case), else bucketed by their new first particle.
  const bool carry = !old_to_new.empty();
  const bool in_order = carry && keeps_order(old_to_new);
  CarriedHistory carried;
  if (carry && !in_order) carried.build(*this, old_to_new, n_mobile);
  // The previous list moves to the spare buffers, and the new one is written into the memory
  // of the list before it (see spare_second_).
  second.swap(spare_second_);
  row_start.swap(spare_row_start_);
  shear.swap(spare_shear_);
  const std::vector<int>& old_second = spare_second_;
  const std::vector<int>& old_row_start = spare_row_start_;
  const std::vector<Vec3>& old_shear = spare_shear_;
  std::vector<int> new_to_old;
  if (in_order) {
    new_to_old.assign(n_mobile, -1);
    for (std::size_t o = 0; o < old_to_new.size(); ++o)
      if (const int m = old_to_new[o]; m >= 0 && m < n_mobile) new_to_old[m] = static_cast<int>(o);
  }

  const bool wraps = periodic.any();
  const MinimumImage image(periodic);
  // Positions and radii in the grid's cell order, so the search reads them in runs.
  const std::vector<int>& items = grid.items();
  std::vector<Vec3>& cell_x = cell_x_;
  std::vector<double>& cell_r = cell_r_;
  fit(cell_x, items.size());
  fit(cell_r, items.size());
// clang-format off
#pragma omp parallel for num_threads(threads) if (n_mobile >= kParallelMin) schedule(static)
  // clang-format on
  for (std::size_t k = 0; k < items.size(); ++k) {
    cell_x[k] = p.x[items[k]];
    cell_r[k] = p.radius[items[k]];
  }

  std::vector<int> row_count(n_mobile, 0), row_begin(n_mobile + 1, 0);
  if (static_cast<int>(part_second_.size()) < threads) part_second_.resize(threads), part_shear_.resize(threads);

// clang-format off
#pragma omp parallel num_threads(threads) if (n_mobile >= kParallelMin)
  // clang-format on
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int lo = static_cast<int>(static_cast<long long>(n_mobile) * t / nt);
    const int hi = static_cast<int>(static_cast<long long>(n_mobile) * (t + 1) / nt);
    std::vector<int>& out_j = part_second_[t];
    std::vector<Vec3>& out_s = part_shear_[t];
    out_j.clear();
    out_s.clear();
    const std::size_t expected =
        old_second.size() / nt + old_second.size() / (8 * nt);  // the last list's share, and room
    out_j.reserve(expected);
    out_s.reserve(expected);
    std::vector<int> row;
    for (int i = lo; i < hi; ++i) {
      row.clear();
      const Vec3 xi = p.x[i];
      const double ri = p.radius[i];
      // relative(d): the pair's relative position, its nearest image where an axis is periodic.
      const auto search = [&](const auto& relative) {
        grid.for_each_run_near(i, [&](int k0, int k1) {
          for (int k = k0; k < k1; ++k) {
            const double cut = ri + cell_r[k] + skin;
            if (relative(Vec3(xi - cell_x[k])).squaredNorm() < cut * cut && items[k] > i) row.push_back(items[k]);
          }
        });
      };
      if (wraps && grid.at_periodic_face(i))
        search(image);
      else
        search([](const Vec3& d) { return d; });
      std::sort(row.begin(), row.end());
      if (in_order) {
        // The old row of i, its partners mapped to new indices: increasing, as row is.
        const int o = new_to_old[i];
        int q = o >= 0 ? old_row_start[o] : 0;
        const int q_end = o >= 0 ? old_row_start[o + 1] : 0;
        for (const int j : row) {
          while (q < q_end && old_to_new[old_second[q]] < j) ++q;  // a removed partner maps to −1
          const bool kept = q < q_end && old_to_new[old_second[q]] == j;
          out_j.push_back(j);
          out_s.push_back(kept ? old_shear[q] : Vec3::Zero());
        }
      } else {
        for (const int j : row) {
          out_j.push_back(j);
          out_s.push_back(carry ? carried.find(i, j) : Vec3::Zero());
        }
      }
      row_count[i] = static_cast<int>(row.size());
    }
// clang-format off
#pragma omp barrier
// clang-format on
// clang-format off
#pragma omp single
    // clang-format on
    {
      for (int i = 0; i < n_mobile; ++i) row_begin[i + 1] = row_begin[i] + row_count[i];
      const std::size_t n_pairs = row_begin[n_mobile];
      fit(first, n_pairs);
      fit(second, n_pairs);
      fit(shear, n_pairs);
    }  // the single's barrier: the rows' places are known
    std::copy(out_j.begin(), out_j.end(), second.begin() + row_begin[lo]);
    std::copy(out_s.begin(), out_s.end(), shear.begin() + row_begin[lo]);
    for (int i = lo; i < hi; ++i) std::fill(first.begin() + row_begin[i], first.begin() + row_begin[i + 1], i);
  }
  force.clear();
  index(p, periodic, threads);
}

void PairList::index(const Particles& p, const PeriodicBox& periodic, int threads) {
  const int n_mobile = static_cast<int>(p.mobile_count());
  const std::size_t n_pairs = first.size();
  image_code.clear();
  row_has_image.clear();
  if (periodic.any()) {
    // Whole periods s ∈ {0, 1, −1} per axis, coded 0, 1, 2 in base 3 (x first): code 0 is no shift.
    const MinimumImage image(periodic);
    for (int code = 0; code < 27; ++code)
      for (int d = 0, c = code; d < 3; ++d, c /= 3) image_shift[code][d] = (c % 3 == 2 ? -1.0 : c % 3) * image.period[d];
    image_code.resize(n_pairs);
// clang-format off
#pragma omp parallel for num_threads(threads > 0 ? threads : omp_get_max_threads()) \
    if (n_mobile >= kParallelMin) schedule(static)
    // clang-format on
    for (std::size_t k = 0; k < n_pairs; ++k) {
      const Vec3 d = p.x[first[k]] - p.x[second[k]];
      int code = 0;
      for (int a = 2; a >= 0; --a) {
        const double periods = -MinimumImage::nearest_integer(d[a] * image.inv_period[a]);
        code = 3 * code + (periods > 0.5 ? 1 : periods < -0.5 ? 2 : 0);
      }
      image_code[k] = static_cast<std::uint8_t>(code);
    }
    row_has_image.assign(n_mobile, 0);
    for (std::size_t k = 0; k < n_pairs; ++k) row_has_image[first[k]] |= image_code[k] != 0;
  }
  has_history.resize(n_pairs);
// clang-format off
#pragma omp parallel for num_threads(threads > 0 ? threads : omp_get_max_threads()) \
    if (n_mobile >= kParallelMin) schedule(static)
  // clang-format on
  for (std::size_t k = 0; k < n_pairs; ++k) has_history[k] = !shear[k].isZero(0.0);
  row_start = row_starts(n_mobile, n_pairs, [&](std::size_t k) { return first[k]; });
  // The blocks: each side (Particles::side_split) cut into the same number of equal blocks,
  // a multiple of kBlockMultiple in all.
  const int split = p.side_split > 0 && p.side_split < p.mobile_count() ? static_cast<int>(p.side_split) : 0;
  const int sides = split > 0 ? 2 : 1;
  const int side_begin[3] = {0, split > 0 ? split : n_mobile, n_mobile};
  int per_side = 1;
  for (int side = 0; side < sides; ++side)
    per_side = std::max(per_side, (side_begin[side + 1] - side_begin[side] + kMaxPairBlock - 1) / kMaxPairBlock);
  const int multiple = kBlockMultiple / sides;
  per_side = (per_side + multiple - 1) / multiple * multiple;
  block_start.assign(1, 0);
  for (int side = 0; side < sides; ++side) {
    const long long lo = side_begin[side], count = side_begin[side + 1] - lo;
    for (int k = 1; k <= per_side; ++k) block_start.push_back(static_cast<int>(lo + count * k / per_side));
  }
  second_side_block = split > 0 ? per_side : 0;
  const int n_blocks = block_count();
  std::vector<int> block_of(n_mobile);
  for (int b = 0; b < n_blocks; ++b)
    std::fill(block_of.begin() + block_start[b], block_of.begin() + block_start[b + 1], b);
  auto crosses = [&](std::size_t k) { return second[k] < n_mobile && block_of[second[k]] != block_of[first[k]]; };
  Buckets crossing = bucket_by(n_mobile, n_pairs, [&](std::size_t k) { return crosses(k) ? second[k] : -1; });
  crossing_start = std::move(crossing.start);
  share_slot.assign(n_pairs, -1);
  for (std::size_t slot = 0; slot < crossing.items.size(); ++slot)
    share_slot[crossing.items[slot]] = static_cast<int>(slot);
  // Each block's distinct partners past its end, and the earlier blocks with pairs into it:
  // blocks in parallel, then in block order.
  std::vector<std::vector<int>> beyond(n_blocks), into(n_blocks);
// clang-format off
#pragma omp parallel for num_threads(threads > 0 ? threads : omp_get_max_threads()) \
    if (n_mobile >= kParallelMin) schedule(static)
  // clang-format on
  for (int b = 0; b < n_blocks; ++b) {
    const int lo = block_start[b], hi = block_start[b + 1];
    std::vector<int>& partners = beyond[b];
    for (int k = row_start[lo]; k < row_start[hi]; ++k)
      if (second[k] >= hi) partners.push_back(second[k]);
    std::sort(partners.begin(), partners.end());
    partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
    std::vector<int>& from = into[b];
    for (int j = lo; j < hi; ++j)
      for (int slot = crossing_start[j]; slot < crossing_start[j + 1]; ++slot)
        from.push_back(block_of[first[crossing.items[slot]]]);
    std::sort(from.begin(), from.end());
    from.erase(std::unique(from.begin(), from.end()), from.end());
  }
  outside_start.assign(n_blocks + 1, 0);
  outside_partners.clear();
  outside_share.clear();
  feeder_start.assign(n_blocks + 1, 0);
  feeders.clear();
  for (int b = 0; b < n_blocks; ++b) {
    for (const int j : beyond[b]) {
      outside_partners.push_back(j);
      outside_share.push_back(j < n_mobile ? crossing_start[j] : -1);
    }
    outside_start[b + 1] = static_cast<int>(outside_partners.size());
    feeders.insert(feeders.end(), into[b].begin(), into[b].end());
    feeder_start[b + 1] = static_cast<int>(feeders.size());
  }
  // Every force computation writes the shares of every crossing pair before it reads them.
  shares.resize(crossing_start[n_mobile]);
  if (force.size() != n_pairs) force.assign(n_pairs, Vec3::Zero());
}

}  // namespace tpms::dem
