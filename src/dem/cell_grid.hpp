#pragma once
// Cell binning of particle centres over their bounding box: the broad phase of the
// neighbour list (docs/DESIGN.md "Neighbours") and the key of the spatial storage order.
#include <algorithm>
#include <array>
#include <vector>

#include "common/vec3.hpp"

namespace tpms::dem {

class CellGrid {
 public:
  // Bins x[0..count). Cells are at least min_cell wide; wider when the box would need more
  // than about 2·count + 64 cells (a far-flung particle), which keeps memory bounded and the
  // search correct.
  void build(const std::vector<Vec3>& x, std::size_t count, double min_cell);

  int cell_count() const { return static_cast<int>(cell_start_.size()) - 1; }
  std::array<int, 3> dims() const { return dims_; }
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
  // around it: up to nine runs, each three cells that follow each other along x.
  template <class Visit>
  void for_each_run_near(int i, Visit&& visit) const {
    const auto c = coords(cell_of_item(i));
    const int x0 = std::max(c[0] - 1, 0), x1 = std::min(c[0] + 1, dims_[0] - 1);
    for (int cz = std::max(c[2] - 1, 0); cz <= std::min(c[2] + 1, dims_[2] - 1); ++cz)
      for (int cy = std::max(c[1] - 1, 0); cy <= std::min(c[1] + 1, dims_[1] - 1); ++cy)
        visit(cell_start_[index(x0, cy, cz)], cell_start_[index(x1, cy, cz) + 1]);
  }
  // visit(j) for every item j in item i's cell and the cells around it.
  template <class Visit>
  void for_each_near(int i, Visit&& visit) const {
    for_each_run_near(i, [&](int lo, int hi) {
      for (int k = lo; k < hi; ++k) visit(items_[k]);
    });
  }

 private:
  Vec3 origin_ = Vec3::Zero();
  double inv_cell_ = 1.0;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<int> cell_start_, items_, item_cell_;
};

}  // namespace tpms::dem
