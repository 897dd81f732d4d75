#pragma once
// An axis-aligned box: the unit cell [-a, a]^3, or an n x m x k array of cells.
#include <algorithm>
#include <array>

#include "common/vec3.hpp"

namespace tpms::surface {

struct Box {
  Vec3 lo;
  Vec3 hi;

  Vec3 size() const { return hi - lo; }
  double volume() const { return size().prod(); }
  bool contains(const Vec3& x) const { return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all(); }
  // Signed distance to the box surface, negative inside (exact inside; exact outside too).
  double signed_distance(const Vec3& x) const {
    const Vec3 c = 0.5 * (lo + hi);
    const Vec3 h = 0.5 * size();
    const Vec3 q = (x - c).cwiseAbs() - h;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  }
};

// The box holding cells[0] x cells[1] x cells[2] cells of edge L: the first cell is the
// paper's [-a, a]^3 (a = L/2) and further cells are added towards +x, +y, +z, so every
// box face lies on a cell face of the periodic lattice.
inline Box cell_array_box(double cell_size, const std::array<int, 3>& cells) {
  const double a = 0.5 * cell_size;
  const Vec3 lo(-a, -a, -a);
  return Box{lo, lo + cell_size * Vec3(cells[0], cells[1], cells[2])};
}

}  // namespace tpms::surface
