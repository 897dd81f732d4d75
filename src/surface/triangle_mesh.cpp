#include "surface/triangle_mesh.hpp"

#include <numeric>

namespace tpms::surface {

double TriangleMesh::volume() const {
  double six_v = 0.0;
  for (const auto& t : triangles) {
    six_v += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]]));
  }
  return six_v / 6.0;
}

double TriangleMesh::area() const {
  double twice = 0.0;
  for (const auto& t : triangles) {
    twice += (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
  }
  return 0.5 * twice;
}

int TriangleMesh::connected_parts() const {
  std::vector<int> parent(vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& t : triangles) {
    parent[root(t[1])] = root(t[0]);
    parent[root(t[2])] = root(t[0]);
  }
  int parts = 0;
  for (int v = 0; v < static_cast<int>(vertices.size()); ++v) parts += root(v) == v;
  return parts;
}

}  // namespace tpms::surface
