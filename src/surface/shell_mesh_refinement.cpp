#include "surface/shell_mesh_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace tpms::surface {
namespace {

constexpr int kNoPlane = -1;

// The clip plane (0..5: lo x, hi x, lo y, hi y, lo z, hi z) a point lies on, if any.
std::uint8_t planes_of(const Vec3& p, const Box& clip, double tolerance) {
  std::uint8_t mask = 0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(p[k] - clip.lo[k]) < tolerance) mask |= 1u << (2 * k);
    if (std::abs(p[k] - clip.hi[k]) < tolerance) mask |= 1u << (2 * k + 1);
  }
  return mask;
}

// The plane all three corners share (a triangle of a flat clip face), or kNoPlane.
int face_plane(const std::array<int, 3>& t, const std::vector<std::uint8_t>& planes) {
  const std::uint8_t common = planes[t[0]] & planes[t[1]] & planes[t[2]];
  for (int k = 0; k < 6; ++k) {
    if (common & (1u << k)) return k;
  }
  return kNoPlane;
}

// Newton steps moving p onto g = 0 along ∇g (kept inside clip plane `plane` if given).
Vec3 onto_wall(const Shell& shell, Vec3 p, int plane, double tolerance) {
  Shell::Hint hint;
  for (int it = 0; it < 20; ++it) {
    Vec3 grad;
    const double g = shell.wall_field(p, grad, &hint);
    if (plane != kNoPlane) grad[plane / 2] = 0.0;
    const double g2 = grad.squaredNorm();
    if (g2 == 0.0) break;
    const Vec3 step = (g / g2) * grad;
    p -= step;
    if (step.norm() < tolerance) break;
  }
  return p;
}

Vec3 wall_normal(const Shell& shell, const Vec3& p) {
  Vec3 grad;
  shell.wall_field(p, grad);
  return grad.normalized();
}

std::uint64_t edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
}

struct Edge {
  int a, b;
  int flat_faces = 0;    // adjacent triangles lying in a clip face
  int plane = kNoPlane;  // that face's plane (a crease edge has one such neighbour)
};

}  // namespace

TriangleMesh refine_towards_shell(const TriangleMesh& mesh, const Shell& shell, const Box& clip, double max_turn,
                                  int max_levels, RefinementStats* stats) {
  const double tolerance = 1e-9 * shell.tpms().cell_size();
  const double min_cos = std::cos(max_turn);
  TriangleMesh out = mesh;
  std::vector<std::uint8_t> planes(out.vertices.size());
  // The clip leaves its cut vertices on the planes to rounding; all others are ≥ 0.6 µm off.
  for (std::size_t v = 0; v < out.vertices.size(); ++v) planes[v] = planes_of(out.vertices[v], clip, 1e-10);
  std::vector<Vec3> normal(out.vertices.size());
#pragma omp parallel for schedule(static)
  for (std::size_t v = 0; v < out.vertices.size(); ++v) normal[v] = wall_normal(shell, out.vertices[v]);

  for (int level = 0; level < max_levels; ++level) {
    // Edges in a fixed order (first appearance), with their neighbours' kinds.
    std::unordered_map<std::uint64_t, int> index;
    std::vector<Edge> edges;
    std::vector<std::array<int, 3>> triangle_edges(out.triangles.size());
    for (std::size_t t = 0; t < out.triangles.size(); ++t) {
      const auto& tri = out.triangles[t];
      const int plane = face_plane(tri, planes);
      for (int k = 0; k < 3; ++k) {
        const int a = tri[k], b = tri[(k + 1) % 3];
        auto [it, inserted] = index.emplace(edge_key(a, b), static_cast<int>(edges.size()));
        if (inserted) edges.push_back({a, b});
        Edge& e = edges[it->second];
        if (plane != kNoPlane) {
          ++e.flat_faces;
          e.plane = plane;
        }
        triangle_edges[t][k] = it->second;
      }
    }
    // Which edges split, and where their midpoints go.
    std::vector<int> midpoint(edges.size(), -1);
    std::vector<std::size_t> to_split;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const Edge& e = edges[i];
      if (e.flat_faces == 2) continue;
      if (normal[e.a].dot(normal[e.b]) < min_cos) to_split.push_back(i);
    }
    if (to_split.empty()) break;
    std::vector<Vec3> new_points(to_split.size()), new_normals(to_split.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t j = 0; j < to_split.size(); ++j) {
      const Edge& e = edges[to_split[j]];
      const Vec3 mid = 0.5 * (out.vertices[e.a] + out.vertices[e.b]);
      Vec3 p = onto_wall(shell, mid, e.flat_faces == 1 ? e.plane : kNoPlane, tolerance);
      p = p.cwiseMax(clip.lo).cwiseMin(clip.hi);
      new_points[j] = p;
      new_normals[j] = wall_normal(shell, p);
    }
    for (std::size_t j = 0; j < to_split.size(); ++j) {
      const Edge& e = edges[to_split[j]];
      midpoint[to_split[j]] = static_cast<int>(out.vertices.size());
      out.vertices.push_back(new_points[j]);
      normal.push_back(new_normals[j]);
      planes.push_back(e.flat_faces == 1 ? static_cast<std::uint8_t>(1u << e.plane) : 0);
    }
    // Re-triangulate: rotate each triangle so its split edges come first, then cut it.
    std::vector<std::array<int, 3>> next;
    next.reserve(out.triangles.size() * 2);
    for (std::size_t t = 0; t < out.triangles.size(); ++t) {
      std::array<int, 3> v = out.triangles[t];
      std::array<int, 3> m{midpoint[triangle_edges[t][0]], midpoint[triangle_edges[t][1]],
                           midpoint[triangle_edges[t][2]]};  // m[k] on edge v[k]–v[k+1]
      const int splits = (m[0] >= 0) + (m[1] >= 0) + (m[2] >= 0);
      if (splits == 0) {
        next.push_back(v);
        continue;
      }
      if (splits == 3) {
        next.push_back({v[0], m[0], m[2]});
        next.push_back({m[0], v[1], m[1]});
        next.push_back({m[2], m[1], v[2]});
        next.push_back({m[0], m[1], m[2]});
        continue;
      }
      // Rotate so that edge 0 is split and, with two splits, edge 1 is the other one.
      for (int r = 0; r < 3; ++r) {
        const bool ok = splits == 1 ? m[0] >= 0 : (m[0] >= 0 && m[1] >= 0);
        if (ok) break;
        std::rotate(v.begin(), v.begin() + 1, v.end());
        std::rotate(m.begin(), m.begin() + 1, m.end());
      }
      if (splits == 1) {
        next.push_back({v[0], m[0], v[2]});
        next.push_back({m[0], v[1], v[2]});
      } else {
        next.push_back({m[0], v[1], m[1]});
        next.push_back({v[0], m[0], m[1]});
        next.push_back({v[0], m[1], v[2]});
      }
    }
    out.triangles = std::move(next);
    if (stats) {
      stats->levels = level + 1;
      stats->split_edges += to_split.size();
    }
  }
  return out;
}

}  // namespace tpms::surface
