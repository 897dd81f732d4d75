#pragma once
// A plain indexed triangle mesh (metres): what the mesher produces and the STL writer and
// the SDF grid consume, so neither needs CGAL's types.
#include <array>
#include <vector>

#include "common/vec3.hpp"

namespace tpms::surface {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside

  // Enclosed volume by the divergence theorem (positive for an outward-oriented closed mesh).
  double volume() const;
  double area() const;
  // Number of edge-connected pieces.
  int connected_parts() const;
};

}  // namespace tpms::surface
