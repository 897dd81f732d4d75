#pragma once
// Frozen–frozen pairs, for the cost study only (KernelSwitches::frozen_pairs, docs/ACCURACY.md):
// a general code such as LIGGGHTS lists the pairs of wall particles with each other and
// evaluates their contact forces, which fix freeze then throws away. This engine never needs
// them; with the switch on it does the same work and keeps the forces here, where nothing
// reads them, so every result stays the same.
#include <vector>

#include "common/vec3.hpp"
#include "dem/cell_grid.hpp"
#include "dem/particles.hpp"

namespace tpms::dem {

struct FrozenPairList {
  // The frozen pairs closer than R_i + R_j + skin (grid: all particles binned).
  void build(const Particles& p, const CellGrid& grid, double skin);
  std::size_t size() const { return first.size(); }

  std::vector<int> first, second;
  std::vector<double> reff, sqrt_meff;  // R*, √m* of each pair
  std::vector<Vec3> force;              // the discarded force on first
};

}  // namespace tpms::dem
