#include "surface/shell_spec.hpp"

#include <cmath>
#include <cstdio>
#include <regex>

#include "common/error.hpp"

namespace tpms::surface {

namespace {
std::string mm(double metres) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g mm", metres * 1e3);
  return buf;
}
}  // namespace

double max_thickness(double cell_size) { return cell_size / 6.0; }

void validate(const ShellSpec& spec) {
  if (!(spec.cell_size > 0.0) || !std::isfinite(spec.cell_size) || spec.cell_size > 1.0) {
    throw Error("cell size " + mm(spec.cell_size) + " is not allowed (allowed: 0 < L <= 1000 mm)");
  }
  if (spec.part) {
    if (!(spec.thickness > 0.0) || !std::isfinite(spec.thickness))
      throw Error("thickness " + mm(spec.thickness) + " must be positive");
    if (spec.cells != std::array<int, 3>{1, 1, 1}) throw Error("cells apply to TPMS arrays, not to a part (cell.stl)");
    if (any_periodic(spec.periodic))
      throw Error("periodic axes '" + periodic_text(spec.periodic) +
                  "' apply to TPMS arrays, not to a part (cell.stl): a part does not repeat");
    if (spec.calibration) throw Error("a calibration applies to TPMS shells, not to a part (cell.stl)");
    const Vec3 size = spec.part->box.size();
    if (!(size.minCoeff() > 0.0) || size.maxCoeff() > 1.0)
      throw Error("the part's box " + mm(size.x()) + " x " + mm(size.y()) + " x " + mm(size.z()) +
                  " is not allowed (allowed: every side above 0, up to 1000 mm)");
    return;
  }
  const double t_max = max_thickness(spec.cell_size);
  if (!(spec.thickness > 0.0) || !std::isfinite(spec.thickness)) {
    throw Error("thickness " + mm(spec.thickness) + " must be positive");
  }
  if (spec.thickness > t_max) {
    throw Error("thickness " + mm(spec.thickness) + " is too large for a " + mm(spec.cell_size) +
                " cell (allowed: 0 < t <= L/6 = " + mm(t_max) + ")");
  }
  for (int c : spec.cells) {
    if (c < 1 || c > kMaxCellsPerAxis) {
      throw Error("cell count " + std::to_string(c) + " is not allowed (allowed: 1 to " +
                  std::to_string(kMaxCellsPerAxis) + " per axis)");
    }
  }
  if (spec.kind == ShellKind::Distance && spec.calibration) {
    throw Error("a calibration applies to the level-set shell only, not to --shell distance");
  }
  if (spec.calibration == Calibration::Paper && !paper_levels(spec.type, spec.cell_size, spec.thickness)) {
    throw Error("the paper gives closed-form levels for schwarz_p and gyroid only, not " +
                std::string(type_name(spec.type)) + " (use --calibration mean-thickness)");
  }
}

Calibration resolved_calibration(const ShellSpec& spec) {
  if (spec.calibration) return *spec.calibration;
  return paper_levels(spec.type, spec.cell_size, spec.thickness) ? Calibration::Paper : Calibration::MeanThickness;
}

Shell make_shell(const ShellSpec& spec) {
  if (spec.part) throw Error("a part (cell.stl) has no TPMS shell");
  validate(spec);
  const Tpms tpms(spec.type, spec.cell_size);
  if (spec.kind == ShellKind::Distance) return Shell::distance(tpms, spec.thickness);
  LevelSetLevels levels{};
  if (resolved_calibration(spec) == Calibration::Paper) {
    levels = *paper_levels(spec.type, spec.cell_size, spec.thickness);
  } else {
    // One period holds every orientation of the surface; 64 lines per cell edge.
    levels =
        mean_thickness_levels(tpms, spec.thickness, cell_array_box(spec.cell_size, {1, 1, 1}), spec.cell_size / 64.0);
  }
  return Shell::level_set(tpms, levels.c2, levels.c3, spec.thickness);
}

Box clip_box(const ShellSpec& spec) { return spec.part ? spec.part->box : cell_array_box(spec.cell_size, spec.cells); }

std::array<int, 3> parse_cells(const std::string& text) {
  static const std::regex pattern(R"((\d+)x(\d+)x(\d+))");
  std::smatch m;
  if (!std::regex_match(text, m, pattern)) {
    throw Error("cells '" + text + "' is malformed (expected NxMxK, e.g. 2x2x1)");
  }
  std::array<int, 3> cells{};
  for (int d = 0; d < 3; ++d) {
    const std::string n = m[d + 1];
    // More digits than an int holds is a count too large, not a malformed one.
    const bool small = n.size() <= 6;
    cells[d] = small ? std::stoi(n) : 0;
    if (!small || cells[d] < 1 || cells[d] > kMaxCellsPerAxis)
      throw Error("cells '" + text + "': " + n + " cells along an axis is not allowed (allowed: 1 to " +
                  std::to_string(kMaxCellsPerAxis) + ")");
  }
  return cells;
}

std::string cells_text(const std::array<int, 3>& n) {
  return std::to_string(n[0]) + "x" + std::to_string(n[1]) + "x" + std::to_string(n[2]);
}

std::array<bool, 3> parse_periodic(const std::string& text) {
  std::array<bool, 3> axes{false, false, false};
  for (const char c : text) {
    const int d = c - 'x';
    if (d < 0 || d > 2 || axes[d])
      throw Error("periodic axes '" + text + "' are not allowed (allowed: any of x, y, z, each once, e.g. \"xy\"; \"\" for none)");
    axes[d] = true;
  }
  return axes;
}

std::string describe(const ShellSpec& spec) {
  if (spec.part) {
    const Vec3 size = spec.part->box.size();
    return "part " + spec.part->source.filename().string() + " (" + std::to_string(spec.part->mesh.triangles.size()) +
           " triangles, box " + mm(size.x()) + " x " + mm(size.y()) + " x " + mm(size.z()) + "), L " +
           mm(spec.cell_size) + ", wall thickness " + mm(spec.thickness);
  }
  std::string s = std::string(type_label(spec.type)) + ", cell " + mm(spec.cell_size) + ", thickness " +
                  mm(spec.thickness) + ", " + std::string(shell_kind_name(spec.kind)) + " shell";
  if (spec.kind == ShellKind::LevelSet) {
    s += " (" + std::string(calibration_name(resolved_calibration(spec))) + " levels)";
  }
  s += ", " + cells_text(spec.cells) + " cells";
  if (any_periodic(spec.periodic)) s += ", periodic " + periodic_text(spec.periodic);
  return s;
}

}  // namespace tpms::surface
