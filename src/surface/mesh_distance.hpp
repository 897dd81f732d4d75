#pragma once
// Exact unsigned distance from a point to a triangle mesh (CGAL AABB tree). OpenVDB's
// narrow band assigns voxels beyond the surface-crossing ones the distance to a nearby
// triangle found by propagation, not always the nearest (seen: 1.8 µm off at 20 µm on a
// finely refined mesh); the SDF grid uses this to make every voxel value exact.
#include <memory>

#include "common/vec3.hpp"
#include "surface/triangle_mesh.hpp"

namespace tpms::surface {

class MeshDistance {
 public:
  explicit MeshDistance(const TriangleMesh& mesh);
  ~MeshDistance();
  double operator()(const Vec3& x) const;  // safe to call from several threads

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tpms::surface
