#pragma once
// The paper's scales (PHYSICS.md §5.5–6): time in units of √(2L/g), velocity in units of √(2gL),
// L the cell edge, g = dem::kGravity; and the six times at which it shows slices and contact
// histograms.
#include <array>
#include <cmath>

namespace tpms::evacuation {

struct Scales {
  double cell_size;  // L (m)
  double gravity;    // g (m/s²)
  double time() const { return std::sqrt(2.0 * cell_size / gravity); }
  double velocity() const { return std::sqrt(2.0 * gravity * cell_size); }
};

inline constexpr std::array<double, 6> kPaperTimes = {0.165, 0.825, 1.49, 2.15, 2.81, 3.47};

}  // namespace tpms::evacuation
