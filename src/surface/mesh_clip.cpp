// CGAL's clip, kept out of every other translation unit (slow to compile).
#include "surface/mesh_clip.hpp"

#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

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
  TriangleMesh out;
  std::vector<int> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  for (const Mesh::Vertex_index u : sm.vertices()) {
    index[u] = static_cast<int>(out.vertices.size());
    const K::Point_3& p = sm.point(u);
    out.vertices.push_back(Vec3(p.x(), p.y(), p.z()));
  }
  for (const Mesh::Face_index f : sm.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (const Mesh::Vertex_index u : CGAL::vertices_around_face(sm.halfedge(f), sm)) t[k++] = index[u];
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace tpms::surface
