#include "dem/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace tpms::dem {

namespace {
// The bits of v spread to every third position (bit k to bit 3k), for 21-bit v.
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// The axis the separator is cut across, and its layer (−1: one side).
struct Separator {
  int axis = 0, layer = -1;
};

Separator find_separator(const Particles& p, const CellGrid& grid, const Vec3& gravity) {
  const std::size_t n = p.mobile_count();
  const auto dims = grid.dims();
  int lo[3] = {dims[0], dims[1], dims[2]}, hi[3] = {-1, -1, -1};
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = grid.coords(grid.cell_of_item(static_cast<int>(i)));
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
  }
  int vertical = -1;  // the axis most along gravity
  if (!gravity.isZero(0.0)) {
    vertical = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(gravity[a]) > std::abs(gravity[vertical])) vertical = a;
  }
  Separator s;
  int span = -1;
  for (int a = 0; a < 3; ++a)
    if (a != vertical && !grid.periodic(a) && hi[a] - lo[a] > span) span = hi[a] - lo[a], s.axis = a;
  // Both axes across gravity periodic (a lattice's column): across gravity, if that is open.
  if (span < 0 && vertical >= 0 && !grid.periodic(vertical)) span = hi[vertical] - lo[vertical], s.axis = vertical;
  if (span < 2) return s;
  std::vector<std::size_t> count(dims[s.axis], 0);
  for (std::size_t i = 0; i < n; ++i) ++count[grid.coords(grid.cell_of_item(static_cast<int>(i)))[s.axis]];
  // The layer m where (below m and m) against (above m) is most even, strictly inside the span.
  std::size_t below = 0;
  long long best = -1;
  for (int m = lo[s.axis]; m <= hi[s.axis]; ++m) {
    const std::size_t above = n - below - count[m];
    if (m > lo[s.axis] && m < hi[s.axis]) {
      const long long gap = std::llabs(static_cast<long long>(below + count[m]) - static_cast<long long>(above));
      if (best < 0 || gap < best) best = gap, s.layer = m;
    }
    below += count[m];
  }
  return s;
}
}  // namespace

SpatialOrder spatial_order(const Particles& p, const CellGrid& grid, const Vec3& gravity) {
  const int n_cells = grid.cell_count();
  std::vector<std::uint64_t> key(n_cells);
  for (int c = 0; c < n_cells; ++c) {
    const auto xyz = grid.coords(c);
    key[c] = spread3(xyz[0]) | spread3(xyz[1]) << 1 | spread3(xyz[2]) << 2;
  }
  std::vector<int> cells(n_cells);
  for (int c = 0; c < n_cells; ++c) cells[c] = c;
  std::sort(cells.begin(), cells.end(), [&](int a, int b) { return key[a] < key[b]; });
  const Separator sep = find_separator(p, grid, gravity);
  // The part each particle goes to: 0 the separator, 1 the lower side, 2 the upper side, 3 frozen.
  std::vector<std::uint8_t> part(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.is_frozen(i)) {
      part[i] = 3;
    } else if (sep.layer >= 0) {
      const int layer = grid.coords(grid.cell_of_item(static_cast<int>(i)))[sep.axis];
      part[i] = layer == sep.layer ? 0 : layer < sep.layer ? 1 : 2;
    }
  }
  SpatialOrder result;
  result.order.reserve(p.size());
  for (int pass = 0; pass < 4; ++pass) {
    if (pass == 2 && sep.layer >= 0) result.side_split = result.order.size();
    for (int c : cells)
      for (const int* it = grid.begin(c); it != grid.end(c); ++it)
        if (part[*it] == pass) result.order.push_back(*it);
  }
  if (result.side_split >= p.mobile_count()) result.side_split = 0;
  return result;
}

}  // namespace tpms::dem
