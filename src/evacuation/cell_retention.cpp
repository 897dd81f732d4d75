#include "evacuation/cell_retention.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/output_file.hpp"

namespace tpms::evacuation {

ArrayCells::ArrayCells(double cell_size, const std::array<int, 3>& cells)
    : n_(cells), size_(cell_size), box_(surface::cell_array_box(cell_size, cells)) {}

int ArrayCells::of(const Vec3& x) const {
  int at[3];
  for (int a = 0; a < 3; ++a)
    at[a] = std::clamp(static_cast<int>(std::floor((x[a] - box_.lo[a]) / size_)), 0, n_[a] - 1);
  return at[0] + n_[0] * (at[1] + n_[1] * at[2]);
}

std::array<int, 3> ArrayCells::index(int cell) const {
  return {cell % n_[0], (cell / n_[0]) % n_[1], cell / (n_[0] * n_[1])};
}

std::string ArrayCells::label(int cell) const {
  const std::array<int, 3> i = index(cell);
  return "cell_" + std::to_string(i[0]) + "_" + std::to_string(i[1]) + "_" + std::to_string(i[2]);
}

std::vector<std::int64_t> ArrayCells::count(const dem::Snapshot& s) const {
  std::vector<std::int64_t> n(static_cast<std::size_t>(size()), 0);
  for (std::size_t k = 0; k < s.x.size(); ++k)
    if (!s.frozen[k]) ++n[static_cast<std::size_t>(of(s.x[k]))];
  return n;
}

namespace {

std::string header(const ArrayCells& cells) {
  std::string h = "step,t_norm";
  for (int c = 0; c < cells.size(); ++c) h += "," + cells.label(c);
  return h;
}

// A cell that started empty has no retention: "nan" (every cell of a lattice starts with
// powder; a cell of another kind of part might not).
void print_percent(std::FILE* f, std::int64_t count, std::int64_t initial) {
  if (initial > 0) std::fprintf(f, ",%.6f", 100.0 * static_cast<double>(count) / static_cast<double>(initial));
  else std::fprintf(f, ",nan");
}

}  // namespace

void write_cell_retention(const std::filesystem::path& path, const ArrayCells& cells,
                          const std::vector<CellCountRow>& rows) {
  write_file_atomically(path, [&](std::FILE* f) {
    std::fprintf(f, "%s\n", header(cells).c_str());
    for (const CellCountRow& r : rows) {
      std::fprintf(f, "%lld,%.6f", static_cast<long long>(r.step), r.t_norm);
      for (std::size_t c = 0; c < r.count.size(); ++c) print_percent(f, r.count[c], rows.front().count[c]);
      std::fprintf(f, "\n");
    }
  });
}

std::vector<CellCountRow> read_cell_retention(const std::filesystem::path& path, const ArrayCells& cells,
                                              const std::vector<std::int64_t>& initial) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line) || line != header(cells))
    throw Error("'" + path.string() + "' is not the retention_cells.csv of this array of cells (missing or damaged)");
  std::vector<CellCountRow> rows;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    CellCountRow r{0, 0.0, std::vector<std::int64_t>(initial.size(), 0)};
    long long step = 0;
    fields >> step >> r.t_norm;
    r.step = step;
    for (std::size_t c = 0; c < initial.size(); ++c) {
      std::string p;
      fields >> p;
      // %.6f of a count over a count below 10^8 identifies the count; a cell that started
      // empty ("nan") gives none back.
      if (initial[c] > 0)
        r.count[c] = std::llround(std::strtod(p.c_str(), nullptr) * static_cast<double>(initial[c]) / 100.0);
    }
    std::string rest;
    if (!fields || (fields >> rest)) throw Error("'" + path.string() + "':" + std::to_string(number) + ": damaged row");
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace tpms::evacuation
