#pragma once
// Where a scalar field changes sign along the axis-parallel lines of a regular grid: the
// surface points used to sample a surface (area-weighted) and to seed the mesher.
#include <functional>
#include <vector>

#include "common/vec3.hpp"
#include "surface/box.hpp"

namespace tpms::surface {

struct LineCrossing {
  Vec3 point;  // on the zero set, to the root-finding tolerance
  int axis;    // 0, 1, 2: the direction of the line that crossed it
};

// Lines run along each axis through the centres of a grid of spacing ≈ `spacing` over the
// box's transverse faces (each line stands for one spacing² of cross-section); each line is
// walked in steps of the same spacing and every bracketed sign change is bisected down to
// `tolerance`. Deterministic order.
std::vector<LineCrossing> line_crossings(const std::function<double(const Vec3&)>& field, const Box& box,
                                         double spacing, double tolerance);

}  // namespace tpms::surface
