#pragma once
// A shell mesh refined towards the smooth shell it approximates. Mesh_3's facets are chords
// of the curved wall, so their normals are off by about curvature × facet size (up to ~9° for
// F-RD at the default resolution); the SDF wall is built from this refinement instead, whose
// facets follow the true wall to a set normal turn.
#include "surface/box.hpp"
#include "surface/shell.hpp"
#include "surface/triangle_mesh.hpp"

namespace tpms::surface {

struct RefinementStats {
  int levels = 0;               // passes that split at least one edge
  std::size_t split_edges = 0;  // over all passes
};

// Every edge on the curved wall whose two end normals turn by more than `max_turn`
// (radians) is split at its midpoint, and the midpoint is moved onto the wall boundary:
// onto the crease curve, within the clip face, for edges where the wall meets a clip face.
// Triangles with 1, 2 or 3 split edges become 2, 3 or 4, so the mesh stays conforming,
// closed and oriented. Edges inside the flat clip faces are never split. Repeated until no
// edge turns more, or `max_levels` passes.
TriangleMesh refine_towards_shell(const TriangleMesh& mesh, const Shell& shell, const Box& clip, double max_turn,
                                  int max_levels, RefinementStats* stats = nullptr);

}  // namespace tpms::surface
