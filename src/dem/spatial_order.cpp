#include "dem/spatial_order.hpp"

#include <algorithm>
#include <cstdint>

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
}  // namespace

std::vector<int> spatial_order(const Particles& p, const CellGrid& grid) {
  const int n_cells = grid.cell_count();
  std::vector<std::uint64_t> key(n_cells);
  for (int c = 0; c < n_cells; ++c) {
    const auto xyz = grid.coords(c);
    key[c] = spread3(xyz[0]) | spread3(xyz[1]) << 1 | spread3(xyz[2]) << 2;
  }
  std::vector<int> cells(n_cells);
  for (int c = 0; c < n_cells; ++c) cells[c] = c;
  std::sort(cells.begin(), cells.end(), [&](int a, int b) { return key[a] < key[b]; });
  std::vector<int> order;
  order.reserve(p.size());
  for (int pass = 0; pass < 2; ++pass)
    for (int c : cells)
      for (const int* it = grid.begin(c); it != grid.end(c); ++it)
        if (p.is_frozen(*it) == (pass == 1)) order.push_back(*it);
  return order;
}

}  // namespace tpms::dem
