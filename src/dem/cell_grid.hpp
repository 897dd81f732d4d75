#pragma once
// Cell binning of particle centres over their bounding box: the broad phase of the
// neighbour list (DESIGN "Neighbours") and the key of the spatial storage order.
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

 private:
  Vec3 origin_ = Vec3::Zero();
  double inv_cell_ = 1.0;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<int> cell_start_, items_, item_cell_;
};

}  // namespace tpms::dem
