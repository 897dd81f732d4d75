#pragma once
// retention_cells.csv (PHYSICS.md §5.7): for an array of N x M x K cells, the retention of each
// cell, the trapped spheres whose centres are in that cell now over those that were in it at
// t = 0, in percent, one column per cell (cell_i_j_k, i along x, j along y, k along z). Powder
// that falls from one cell into another counts in the cell it is in, so a cell below others
// can go above 100 % (a cell that started empty reads "nan"). Each present sphere is in exactly
// one cell (a centre on a face between two cells belongs to the upper one, the array's outer hi
// faces to the last), so the cells' counts add up to retention.csv's count.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/vec3.hpp"
#include "dem/simulation.hpp"
#include "surface/box.hpp"

namespace tpms::evacuation {

// Which cell of the array a centre lies in.
class ArrayCells {
 public:
  ArrayCells(double cell_size, const std::array<int, 3>& cells);

  int size() const { return n_[0] * n_[1] * n_[2]; }
  // The cell of a centre in the array's box: i + N (j + M k), each index clamped to the array.
  int of(const Vec3& x) const;
  std::array<int, 3> index(int cell) const;
  std::string label(int cell) const;  // "cell_i_j_k"
  // The mobile spheres of s in each cell.
  std::vector<std::int64_t> count(const dem::Snapshot& s) const;

 private:
  std::array<int, 3> n_;
  double size_;
  surface::Box box_;
};

struct CellCountRow {
  std::int64_t step;
  double t_norm;
  std::vector<std::int64_t> count;  // per cell
};

// Rewrites the whole file atomically; each cell's percent is of its count in rows.front().
void write_cell_retention(const std::filesystem::path& path, const ArrayCells& cells,
                          const std::vector<CellCountRow>& rows);
// The rows of a file write_cell_retention wrote, the counts recovered with the first row's
// (initial) counts. Throws Error if the file is missing, damaged or of another array.
std::vector<CellCountRow> read_cell_retention(const std::filesystem::path& path, const ArrayCells& cells,
                                              const std::vector<std::int64_t>& initial);

}  // namespace tpms::evacuation
