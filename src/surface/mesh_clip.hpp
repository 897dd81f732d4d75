#pragma once
// A closed mesh's solid cut to a box (CGAL Polygon Mesh Processing's clip, the cut faces
// closed): the piece of a part that `tpms_dem drain-map --extract` writes for a DEM run.
#include "surface/box.hpp"
#include "surface/triangle_mesh.hpp"

namespace tpms::surface {

// The solid of `mesh` (closed, outward oriented, not self-intersecting) inside `box`, closed
// along the box's faces; empty where they do not meet.
TriangleMesh clip_to_box(const TriangleMesh& mesh, const Box& box);

}  // namespace tpms::surface
