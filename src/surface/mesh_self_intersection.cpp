// CGAL's solid checks of a part, kept out of every other translation unit (slow to compile).
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include "surface/cgal_surface_mesh.hpp"
#include "surface/part.hpp"

namespace tpms::surface {

SolidCheck check_solid(const TriangleMesh& mesh) {
  const std::optional<CgalMesh> sm = to_cgal_mesh(mesh);
  if (!sm) return SolidCheck::NonManifoldVertex;
  if (CGAL::Polygon_mesh_processing::does_self_intersect(*sm)) return SolidCheck::SelfIntersects;
  if (!CGAL::Polygon_mesh_processing::does_bound_a_volume(*sm)) return SolidCheck::DoesNotBoundAVolume;
  return SolidCheck::Ok;
}

}  // namespace tpms::surface
