#pragma once
// The Verlet list (DESIGN "Neighbours"): every pair closer than R_i + R_j + skin, stored
// once with first < second (so first is mobile: frozen–frozen pairs are never listed), sorted
// by (first, second); the tangential history of each pair lives here and is carried across
// rebuilds.
#include <vector>

#include "common/vec3.hpp"
#include "dem/cell_grid.hpp"
#include "dem/particles.hpp"

namespace tpms::dem {

class PairList {
 public:
  // old_to_new maps the particle indices of the previous build to the current ones (−1: the
  // particle is gone); the histories of previous pairs follow it. Empty: no previous build.
  void build(const Particles& p, const CellGrid& grid, double skin,
             const std::vector<int>& old_to_new, int threads);

  std::size_t size() const { return first.size(); }
  // Recomputes row_start, incident and geometry from first and second (after build or a
  // restore).
  void index(const Particles& p);
  // Pairs [row_start[i], row_start[i+1]) have first == i (i < mobile count).
  std::vector<int> first, second, row_start;
  // For a mobile particle j, incident[incident_start[j] .. incident_start[j+1]) lists the
  // pairs with second == j, in increasing pair order.
  std::vector<int> incident_start, incident;
  std::vector<Vec3> shear;              // ξ, the tangential spring of the pair (SPEC §2)
  // Per pair, fixed while listed: R* = R_i R_j / (R_i + R_j) and √m* (m* = m_i for a frozen j).
  struct Geometry {
    double reff, sqrt_meff;
  };
  std::vector<Geometry> geometry;
  std::vector<Vec3> force_j, torque_j;  // j's share from the last force evaluation
};

}  // namespace tpms::dem
