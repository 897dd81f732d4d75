#pragma once
// Fractions of a box taken by the wall and by each side of a shell, by stratified
// Monte-Carlo sampling (one jittered point in each of n³ sub-cubes, reproducible from seed).
#include <cstdint>

#include "surface/box.hpp"
#include "surface/shell.hpp"

namespace tpms::surface {

struct VolumeFractions {
  double wall = 0.0, side_a = 0.0, side_b = 0.0;  // sum to 1
  std::uint64_t points = 0;
};

VolumeFractions volume_fractions(const Shell& shell, const Box& box, int points_per_axis, std::uint64_t seed);

}  // namespace tpms::surface
