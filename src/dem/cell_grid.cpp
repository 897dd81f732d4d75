#include "dem/cell_grid.hpp"

#include <algorithm>
#include <cmath>

#include "common/buckets.hpp"

namespace tpms::dem {

void CellGrid::build(const std::vector<Vec3>& x, std::size_t count, double min_cell) {
  Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
  if (count > 0) {
    lo = hi = x[0];
    for (std::size_t i = 1; i < count; ++i) {
      lo = lo.cwiseMin(x[i]);
      hi = hi.cwiseMax(x[i]);
    }
  }
  const Vec3 extent = hi - lo;
  const double max_cells = 2.0 * static_cast<double>(count) + 64.0;
  double cell = min_cell;
  for (;;) {
    double cells = 1.0;
    for (int d = 0; d < 3; ++d) cells *= std::floor(extent[d] / cell) + 1.0;
    if (cells <= max_cells) break;
    cell *= std::max(1.01, std::cbrt(cells / max_cells));
  }
  origin_ = lo;
  inv_cell_ = 1.0 / cell;
  for (int d = 0; d < 3; ++d) dims_[d] = static_cast<int>(std::floor(extent[d] / cell)) + 1;
  const int n_cells = dims_[0] * dims_[1] * dims_[2];
  item_cell_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    int c[3];
    for (int d = 0; d < 3; ++d)
      c[d] = std::clamp(static_cast<int>((x[i][d] - origin_[d]) * inv_cell_), 0, dims_[d] - 1);
    item_cell_[i] = index(c[0], c[1], c[2]);
  }
  Buckets b = bucket_by(n_cells, count, [&](std::size_t i) { return item_cell_[i]; });
  cell_start_ = std::move(b.start);
  items_ = std::move(b.items);
}

std::array<int, 3> CellGrid::coords(int cell) const {
  const int cx = cell % dims_[0];
  const int cy = (cell / dims_[0]) % dims_[1];
  const int cz = cell / (dims_[0] * dims_[1]);
  return {cx, cy, cz};
}

}  // namespace tpms::dem
