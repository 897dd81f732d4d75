#pragma once
// What a user asks for (type, cell, thickness, kind, calibration, array of cells, periodic axes), checked,
// and turned into a Shell and the box it is clipped to.
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "common/axes.hpp"
#include "surface/box.hpp"
#include "surface/level_set_calibration.hpp"
#include "surface/part.hpp"
#include "surface/shell.hpp"

namespace tpms::surface {

struct ShellSpec {
  TpmsType type = TpmsType::IWP;
  double cell_size = 4.5e-3;  // L = 100 d_p (paper)
  double thickness = 180e-6;  // 4 d_p (paper)
  ShellKind kind = ShellKind::LevelSet;
  std::optional<Calibration> calibration;  // level-set only; default: paper where it exists
  std::array<int, 3> cells{1, 1, 1};
  // The box's periodic axes (x, y, z): the array repeats along them, and powder leaves only
  // through the other faces (docs/DESIGN.md "Periodic boundaries"). TPMS arrays only.
  std::array<bool, 3> periodic{false, false, false};
  // A user's part instead of a TPMS (PHYSICS.md §5.8): its solid is the wall, thickness the
  // wall particles' shell inside its surface, cell_size the length scale L of t/√(2L/g), and
  // the box its bounding box; type, kind, calibration and cells do not apply.
  std::shared_ptr<const Part> part;
};

// The largest thickness accepted: L/6 (4 d_p in a 30 d_p cell), inside the range where both sides of every type
// stay open and the distance band is still thinner than the surface's curvature radius.
double max_thickness(double cell_size);

// Throws Error naming the bad value and what is allowed.
void validate(const ShellSpec& spec);

// The calibration a spec resolves to (paper for Schwarz-P and Gyroid, else mean-thickness).
Calibration resolved_calibration(const ShellSpec& spec);

// The TPMS shell of a spec without a part.
Shell make_shell(const ShellSpec& spec);

// The powder's box: the cell array's, or the part's bounding box.
Box clip_box(const ShellSpec& spec);

// The most cells along one axis of an array.
inline constexpr int kMaxCellsPerAxis = 16;

// "NxMxK" → {N, M, K}; throws Error naming the text: malformed, or a count outside 1..16.
std::array<int, 3> parse_cells(const std::string& text);
// {N, M, K} → "NxMxK", as parse_cells reads it (an array of cells, a voxel grid's size).
std::string cells_text(const std::array<int, 3>& n);

// "xy" → {true, true, false}: any of x, y, z once each, in any order; "" none. Throws Error
// naming the text otherwise.
std::array<bool, 3> parse_periodic(const std::string& text);
// The text back: periodic_text (common/axes.hpp).

std::string describe(const ShellSpec& spec);  // one line, units included

}  // namespace tpms::surface
