#pragma once
// The levels C2, C3 of a level-set shell of requested thickness t (PHYSICS.md §4).
//  - paper: the closed forms of the paper's appendix, Schwarz-P C2 = sin(πt/(2a)) = −C3 and
//    Gyroid C2 = −√2 sin(πt/(2a)) = −C3 (thickness exact along one line of the cell);
//  - mean-thickness, for all six types: each bounding level set lies at an area-weighted mean
//    normal distance of t/2 from f = 0, measured over f = 0 inside the cell, so the band's
//    mean normal thickness is t and it sits centred on the surface on average.
#include <optional>
#include <string>
#include <string_view>

#include "surface/box.hpp"
#include "surface/tpms.hpp"

namespace tpms::surface {

enum class Calibration { Paper, MeanThickness };

std::string_view calibration_name(Calibration c);  // "paper" | "mean-thickness"
Calibration parse_calibration(const std::string& name);

struct LevelSetLevels {
  double c2;
  double c3;
};

// The paper's closed form, for Schwarz-P and the Gyroid only.
std::optional<LevelSetLevels> paper_levels(TpmsType type, double cell_size, double thickness);

// The mean-thickness rule, measured on a sampling of f = 0 of spacing `spacing` in `box`.
// C2 is the positive level, C3 the negative one.
LevelSetLevels mean_thickness_levels(const Tpms& tpms, double thickness, const Box& box, double spacing);

}  // namespace tpms::surface
