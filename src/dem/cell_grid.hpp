#pragma once
// Cell binning of particle centres over their bounding box: the broad phase of the
// neighbour list (docs/DESIGN.md "Neighbours") and the key of the spatial storage order.
#include <algorithm>
#include <array>
#include <vector>

#include "common/vec3.hpp"
#include "dem/periodic.hpp"

namespace tpms::dem {

class CellGrid {
 public:
  // Bins x[0..count). Cells are at least min_cell wide; wider when the box would need more
  // than about 2·count + 64 cells (a far-flung particle), which keeps memory bounded and the
  // search correct. Along a periodic axis (periodic.hpp) the grid spans the periodic box in a
  // whole number of cells, at least three, and the cells at its two faces are neighbours; the
  // positions must lie in the box (wrapped).
  void build(const std::vector<Vec3>& x, std::size_t count, double min_cell, const PeriodicBox& periodic = {});

  int cell_count() const { return static_cast<int>(cell_start_.size()) - 1; }
  std::array<int, 3> dims() const { return dims_; }
  bool periodic(int axis) const { return periodic_[axis]; }
  int cell_of_item(int i) const { return item_cell_[i]; }
  std::array<int, 3> coords(int cell) const;
  int index(int cx, int cy, int cz) const { return (cz * dims_[1] + cy) * dims_[0] + cx; }
  // Items of a cell, in increasing index order.
  const int* begin(int cell) const { return items_.data() + cell_start_[cell]; }
  const int* end(int cell) const { return items_.data() + cell_start_[cell + 1]; }
  // The items in cell order: those of cell c are items()[start(c) .. start(c + 1)).
  const std::vector<int>& items() const { return items_; }
  int start(int cell) const { return cell_start_[cell]; }
  // visit(lo, hi) for the runs of items()[lo .. hi) that make up item i's cell and the cells
  // around it: up to nine runs, each of the cells that follow each other along x (eighteen
  // where a periodic x splits a run at the box's faces). Every cell is visited once.
  template <class Visit>
  void for_each_run_near(int i, Visit&& visit) const {
    const auto c = coords(cell_of_item(i));
    int ys[3], zs[3], x_runs[2][2];
    const int ny = around(1, c[1], ys), nz = around(2, c[2], zs);
    int nx = 1;
    x_runs[0][0] = std::max(c[0] - 1, 0);
    x_runs[0][1] = std::min(c[0] + 1, dims_[0] - 1);
    if (periodic_[0] && c[0] == 0) x_runs[nx][0] = x_runs[nx][1] = dims_[0] - 1, ++nx;
    if (periodic_[0] && c[0] == dims_[0] - 1) x_runs[nx][0] = x_runs[nx][1] = 0, ++nx;
    for (int kz = 0; kz < nz; ++kz)
      for (int ky = 0; ky < ny; ++ky)
        for (int kx = 0; kx < nx; ++kx)
          visit(cell_start_[index(x_runs[kx][0], ys[ky], zs[kz])], cell_start_[index(x_runs[kx][1], ys[ky], zs[kz]) + 1]);
  }
  // Whether item i's cell lies at a face of a periodic axis: only there do the cells around it
  // wrap, and a neighbour may be an image.
  bool at_periodic_face(int i) const {
    const auto c = coords(cell_of_item(i));
    for (int d = 0; d < 3; ++d)
      if (periodic_[d] && (c[d] == 0 || c[d] == dims_[d] - 1)) return true;
    return false;
  }
  // visit(j) for every item j in item i's cell and the cells around it.
  template <class Visit>
  void for_each_near(int i, Visit&& visit) const {
    for_each_run_near(i, [&](int lo, int hi) {
      for (int k = lo; k < hi; ++k) visit(items_[k]);
    });
  }

 private:
  // The coordinates along axis d of the cells next to coordinate c, c's own included, in
  // increasing order along an open axis; their number.
  int around(int d, int c, int* out) const {
    int n = 0;
    if (periodic_[d]) {
      out[n++] = (c + dims_[d] - 1) % dims_[d];
      out[n++] = c;
      out[n++] = (c + 1) % dims_[d];
      return n;
    }
    for (int k = std::max(c - 1, 0); k <= std::min(c + 1, dims_[d] - 1); ++k) out[n++] = k;
    return n;
  }

  Vec3 origin_ = Vec3::Zero();
  std::array<double, 3> inv_cell_{1.0, 1.0, 1.0};
  std::array<int, 3> dims_{1, 1, 1};
  std::array<bool, 3> periodic_{false, false, false};
  std::vector<int> cell_start_, items_, item_cell_;
};

}  // namespace tpms::dem
