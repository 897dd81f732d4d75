#include "surface/part.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "surface/stl.hpp"

namespace tpms::surface {

namespace {

std::string fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

void check_part_mesh(const TriangleMesh& mesh, const std::string& name) {
  if (mesh.triangles.empty()) throw Error(name + " has no triangles (allowed: a closed surface)");
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k)
    if (!mesh.vertices[k].allFinite())
      throw Error(name + ": vertex " + std::to_string(k) + " is not a finite number (allowed: finite coordinates)");
  // Every directed edge once, and its reverse once: closed, manifold and consistently oriented.
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const auto& t = mesh.triangles[k];
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0] || (b - a).cross(c - a).squaredNorm() == 0.0)
      throw Error(name + ": triangle " + std::to_string(k) + " has no area (allowed: non-degenerate triangles)");
    for (int e = 0; e < 3; ++e)
      if (++directed[{t[e], t[(e + 1) % 3]}] > 1)
        throw Error(name + ": the edge between vertices " + std::to_string(t[e]) + " and " +
                    std::to_string(t[(e + 1) % 3]) +
                    " is used twice in one direction (non-manifold or "
                    "inconsistently oriented; allowed: a closed, consistently oriented surface)");
  }
  std::size_t open = 0;
  for (const auto& [edge, count] : directed) open += !directed.count({edge.second, edge.first});
  if (open > 0)
    throw Error(name + " is open: " + std::to_string(open) +
                " edges have a triangle on one side only (allowed: a "
                "closed surface)");
  const double volume = mesh.volume();
  if (!(volume > 0.0))
    throw Error(name + " is inside-out: its triangles face inwards (enclosed volume " + std::to_string(volume * 1e9) +
                " mm^3; allowed: outward-oriented, positive volume)");
  switch (check_solid(mesh)) {
    case SolidCheck::Ok: break;
    case SolidCheck::NonManifoldVertex:
      throw Error(name + " has a vertex where pieces of the surface touch (allowed: a 2-manifold surface)");
    case SolidCheck::SelfIntersects:
      throw Error(name + " self-intersects (allowed: a surface that does not cross itself)");
    case SolidCheck::DoesNotBoundAVolume:
      throw Error(name +
                  " has a piece that faces inwards or nests wrongly: it does not bound a volume (allowed: "
                  "outward-oriented pieces)");
  }
}

std::shared_ptr<const Part> load_part(const std::filesystem::path& stl, const std::string& expected_fingerprint) {
  auto part = std::make_shared<Part>();
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(stl, ec);
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(absolute, ec);
  part->source = ec ? absolute : canonical;  // one spelling per file, so configs compare equal
  const std::string name = "STL '" + stl.string() + "'";
  std::ifstream in(stl, std::ios::binary);
  if (!in) throw Error("cannot open " + name);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  part->fingerprint = fnv1a(bytes);
  if (!expected_fingerprint.empty() && part->fingerprint != expected_fingerprint)
    throw Error(name + " has changed since the scene was packed (fingerprint " + part->fingerprint + ", the scene's " +
                expected_fingerprint + ")");
  part->mesh = read_stl(stl, bytes);
  // The bytes a scene was packed from passed the checks then (CGAL's take seconds on a large part).
  if (expected_fingerprint.empty()) check_part_mesh(part->mesh, name);
  Vec3 lo = part->mesh.vertices.front(), hi = lo;
  for (const Vec3& v : part->mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  part->shift = -0.5 * (lo + hi);
  for (Vec3& v : part->mesh.vertices) v += part->shift;
  part->box = Box{lo + part->shift, hi + part->shift};
  return part;
}

}  // namespace tpms::surface
