#pragma once
// The shell solid clipped to a box, meshed with CGAL Mesh_3 and checked with CGAL's Polygon
// Mesh Processing: closed, manifold, outward oriented, bounding a volume, free of
// self-intersections. Nothing is returned that fails a check.
#include <functional>

#include "surface/box.hpp"
#include "surface/shell.hpp"
#include "surface/triangle_mesh.hpp"

namespace tpms::surface {

struct MeshOptions {
  double facet_size = 60e-6;  // upper bound on the surface Delaunay ball radius (m)
  double facet_distance = 0;  // max facet–surface deviation (m); 0: facet_size / 40
  double facet_angle = 25.0;  // lower bound on facet angles (degrees)
};

// The default resolution: facets of a third of the wall thickness (60 µm for the paper's
// 180 µm shell); the facet distance bound keeps curved parts accurate regardless.
MeshOptions default_mesh_options(double thickness);

// Expected triangle count for a wall of the given boundary area, at these options.
double expected_triangles(double boundary_area, const MeshOptions& options);

// progress(stage) is told what is happening ("meshing", "clipping", "checking").
TriangleMesh mesh_shell(const Shell& shell, const Box& clip, const MeshOptions& options,
                        const std::function<void(const char*)>& progress = {});

}  // namespace tpms::surface
