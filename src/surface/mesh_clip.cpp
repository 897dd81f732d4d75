// CGAL's clip, kept out of every other translation unit (slow to compile).
#include "surface/mesh_clip.hpp"

#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <map>
#include <vector>

#include "common/error.hpp"
#include "surface/cgal_surface_mesh.hpp"

namespace tpms::surface {

TriangleMesh clip_to_box(const TriangleMesh& mesh, const Box& box) {
  using K = CgalKernel;
  using Mesh = CgalMesh;
  std::optional<Mesh> cgal = to_cgal_mesh(mesh);
  if (!cgal) throw Error("clip_to_box: the mesh is not a 2-manifold surface");
  Mesh& sm = *cgal;
  const K::Iso_cuboid_3 cuboid(K::Point_3(box.lo.x(), box.lo.y(), box.lo.z()),
                               K::Point_3(box.hi.x(), box.hi.y(), box.hi.z()));
  namespace params = CGAL::parameters;
  if (!CGAL::Polygon_mesh_processing::clip(sm, cuboid, params::clip_volume(true)))
    throw Error("clip_to_box: CGAL could not cut the mesh to the box");
  CGAL::Polygon_mesh_processing::triangulate_faces(sm);

  // The corners as a binary STL stores them (floats in mm), corners that then coincide merged
  // (a cut point and a corner of the part a rounding apart) and the triangles left without area
  // dropped (the edge between two merged corners collapses with its two triangles), so the
  // written file reads back as this mesh.
  TriangleMesh out;
  std::map<std::array<float, 3>, int> merged;
  std::vector<int> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  for (const Mesh::Vertex_index u : sm.vertices()) {
    const K::Point_3& p = sm.point(u);
    const std::array<float, 3> f{static_cast<float>(p.x() * 1e3), static_cast<float>(p.y() * 1e3),
                                 static_cast<float>(p.z() * 1e3)};
    const auto [it, added] = merged.emplace(f, static_cast<int>(out.vertices.size()));
    if (added) out.vertices.push_back(Vec3(f[0], f[1], f[2]) / 1e3);
    index[u] = it->second;
  }
  for (const Mesh::Face_index f : sm.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (const Mesh::Vertex_index u : CGAL::vertices_around_face(sm.halfedge(f), sm)) t[k++] = index[u];
    if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) out.triangles.push_back(t);
  }
  return out;
}

}  // namespace tpms::surface
