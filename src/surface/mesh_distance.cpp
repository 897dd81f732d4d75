// CGAL's AABB tree, kept out of every other translation unit (slow to compile).
#include "surface/mesh_distance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <vector>

namespace tpms::surface {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = K::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
}  // namespace

struct MeshDistance::Impl {
  std::vector<Triangle> triangles;
  Tree tree;
};

MeshDistance::MeshDistance(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  const auto point = [&](int v) {
    const Vec3& p = mesh.vertices[v];
    return K::Point_3(p.x(), p.y(), p.z());
  };
  impl_->triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Triangle tri(point(t[0]), point(t[1]), point(t[2]));
    if (!tri.is_degenerate()) impl_->triangles.push_back(tri);  // no area: no nearest point
  }
  impl_->tree.insert(impl_->triangles.begin(), impl_->triangles.end());
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
}

MeshDistance::~MeshDistance() = default;

double MeshDistance::operator()(const Vec3& x) const {
  return std::sqrt(impl_->tree.squared_distance(K::Point_3(x.x(), x.y(), x.z())));
}

}  // namespace tpms::surface
