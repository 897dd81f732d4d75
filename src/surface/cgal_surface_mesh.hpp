#pragma once
// A TriangleMesh as a CGAL Surface_mesh, for the translation units that use CGAL's Polygon Mesh
// Processing (mesh_self_intersection.cpp, mesh_clip.cpp); include it nowhere else (slow to compile).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <optional>
#include <vector>

#include "surface/triangle_mesh.hpp"

namespace tpms::surface {

using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;

// Empty where a triangle cannot be added (the surface is not a 2-manifold).
inline std::optional<CgalMesh> to_cgal_mesh(const TriangleMesh& mesh) {
  CgalMesh sm;
  std::vector<CgalMesh::Vertex_index> v;
  v.reserve(mesh.vertices.size());
  for (const Vec3& p : mesh.vertices) v.push_back(sm.add_vertex(CgalKernel::Point_3(p.x(), p.y(), p.z())));
  for (const auto& t : mesh.triangles)
    if (sm.add_face(v[t[0]], v[t[1]], v[t[2]]) == CgalMesh::null_face()) return std::nullopt;
  return sm;
}

}  // namespace tpms::surface
