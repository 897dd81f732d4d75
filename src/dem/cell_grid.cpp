#include "dem/cell_grid.hpp"

#include <algorithm>
#include <cmath>

#include "common/buckets.hpp"
#include "common/error.hpp"

namespace tpms::dem {

void CellGrid::build(const std::vector<Vec3>& x, std::size_t count, double min_cell, const PeriodicBox& periodic) {
  Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
  if (count > 0) {
    lo = hi = x[0];
    for (std::size_t i = 1; i < count; ++i) {
      lo = lo.cwiseMin(x[i]);
      hi = hi.cwiseMax(x[i]);
    }
  }
  periodic_ = periodic.axis;
  for (int d = 0; d < 3; ++d)
    if (periodic_[d]) lo[d] = periodic.lo[d], hi[d] = periodic.hi[d];
  const Vec3 extent = hi - lo;
  // Cells along axis d for cells at least `cell` wide: a whole number spanning a periodic
  // box, never fewer than three (a few spheres left in a tall column widen the cells of the
  // open axes, not these), one more than fit in an open extent.
  const auto cells_along = [&](int d, double cell) {
    return periodic_[d] ? std::max(std::floor(extent[d] / cell), std::min(3.0, std::floor(extent[d] / min_cell)))
                        : std::floor(extent[d] / cell) + 1.0;
  };
  const double max_cells = 2.0 * static_cast<double>(count) + 64.0;
  double cell = min_cell;
  for (;;) {
    double cells = 1.0;
    for (int d = 0; d < 3; ++d) cells *= std::max(cells_along(d, cell), 1.0);
    if (cells <= max_cells) break;
    cell *= std::max(1.01, std::cbrt(cells / max_cells));
  }
  origin_ = lo;
  for (int d = 0; d < 3; ++d) {
    dims_[d] = static_cast<int>(cells_along(d, cell));
    if (periodic_[d] && dims_[d] < 3)
      throw Error(std::string("periodic axis ") + static_cast<char>('x' + d) + ": the box is " +
                  std::to_string(extent[d] * 1e6) + " um long, less than three neighbour cells of " +
                  std::to_string(min_cell * 1e6) + " um (the largest diameter plus the skin)");
    inv_cell_[d] = periodic_[d] ? dims_[d] / extent[d] : 1.0 / cell;
  }
  const int n_cells = dims_[0] * dims_[1] * dims_[2];
  item_cell_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    int c[3];
    for (int d = 0; d < 3; ++d)
      c[d] = std::clamp(static_cast<int>((x[i][d] - origin_[d]) * inv_cell_[d]), 0, dims_[d] - 1);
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
