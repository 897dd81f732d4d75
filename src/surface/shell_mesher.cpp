// The only translation unit that includes CGAL's meshing headers (they are slow to compile).
#include "surface/shell_mesher.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <cmath>
#include <map>
#include <vector>

#include "common/error.hpp"
#include "surface/line_crossings.hpp"

namespace tpms::surface {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using LabeledDomain = CGAL::Labeled_mesh_domain_3<K>;

// Two changes to CGAL's labelled implicit domain:
//  - CGAL's default initialisation shoots random rays from the bounding sphere's centre and
//    misses a thin sheet; this domain starts instead from points where grid lines cross the
//    wall boundary, which reach every connected piece of it;
//  - CGAL locates the surface on a segment by bisecting labels; this domain uses the wall
//    field's values (Illinois false position), several times fewer field evaluations.
class SeededDomain : public LabeledDomain {
 public:
  using Field = std::function<double(const Point&)>;
  SeededDomain(const Field& field, const CGAL::Bbox_3& bbox, double error_bound, std::vector<Point> seeds)
      : LabeledDomain(
            [field](const Point& p) { return field(p) < 0.0 ? 1 : 0; }, bbox,
            error_bound / (0.5 * std::sqrt(CGAL::squared_distance(Point(bbox.xmin(), bbox.ymin(), bbox.zmin()),
                                                                  Point(bbox.xmax(), bbox.ymax(), bbox.zmax()))))),
        field_(field), error_bound_(error_bound), seeds_(std::move(seeds)) {}

  Index surface_index() const { return index_from_surface_patch_index(Surface_patch_index(0, 1)); }

  struct Construct_initial_points {
    const SeededDomain& domain;
    template <class OutputIterator>
    OutputIterator operator()(OutputIterator out, int = 0) const {
      for (const Point& p : domain.seeds_) *out++ = std::make_pair(p, domain.surface_index());
      return out;
    }
  };
  Construct_initial_points construct_initial_points_object() const { return {*this}; }

  struct Construct_intersection {
    const SeededDomain& domain;
    Intersection operator()(const Segment_3& s) const { return domain.locate(s.source(), s.target()); }
    Intersection operator()(const Ray_3& r) const { return clipped(r); }
    Intersection operator()(const Line_3& l) const { return clipped(l); }

   private:
    template <class Query>
    Intersection clipped(const Query& q) const {
      const auto c = CGAL::intersection(q, domain.bounding_box());
      if (c) {
        if (const Segment_3* s = boost::get<Segment_3>(&*c)) return (*this)(*s);
      }
      return Intersection();
    }
  };
  Construct_intersection construct_intersection_object() const { return {*this}; }

 private:
  Intersection locate(const Point& a, const Point& b) const {
    double ga = field_(a), gb = field_(b);
    if ((ga < 0.0) == (gb < 0.0)) return Intersection();
    const Vector_3 ab = b - a;
    const double length = std::sqrt(ab.squared_length());
    double ta = 0.0, tb = 1.0;
    int last_side = 0;
    for (int it = 0; it < 100 && (tb - ta) * length > error_bound_; ++it) {
      double t = tb - gb * (tb - ta) / (gb - ga);
      if (!(t > ta && t < tb)) t = 0.5 * (ta + tb);
      const double g = field_(a + t * ab);
      if ((g < 0.0) == (gb < 0.0)) {
        tb = t;
        gb = g;
        if (last_side == 1) ga *= 0.5;  // Illinois: halve the stale end's weight
        last_side = 1;
      } else {
        ta = t;
        ga = g;
        if (last_side == -1) gb *= 0.5;
        last_side = -1;
      }
    }
    return Intersection(a + 0.5 * (ta + tb) * ab, surface_index(), 2);
  }

  Field field_;
  double error_bound_;
  std::vector<Point> seeds_;
};

// Remembers the field's value at recently queried points (a direct-mapped table keyed by
// the point's exact coordinates): a pure function's memo, so results are unchanged.
class FieldMemo {
 public:
  explicit FieldMemo(std::function<double(const Vec3&)> field) : field_(std::move(field)), entries_(kSize) {}
  double operator()(const Vec3& x) {
    const std::size_t h =
        std::hash<double>()(x.x()) ^ (std::hash<double>()(x.y()) * 31) ^ (std::hash<double>()(x.z()) * 131);
    Entry& e = entries_[h & (kSize - 1)];
    if (!e.used || e.x != x) e = {x, field_(x), true};
    return e.value;
  }

 private:
  static constexpr std::size_t kSize = 1 << 16;
  struct Entry {
    Vec3 x = Vec3::Zero();
    double value = 0.0;
    bool used = false;
  };
  std::function<double(const Vec3&)> field_;
  std::vector<Entry> entries_;
};

using Tr = CGAL::Mesh_triangulation_3<SeededDomain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

TriangleMesh to_triangle_mesh(const SurfaceMesh& sm) {
  TriangleMesh mesh;
  std::map<SurfaceMesh::Vertex_index, int> index;
  for (auto v : sm.vertices()) {
    index[v] = static_cast<int>(mesh.vertices.size());
    const Point& p = sm.point(v);
    mesh.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto f : sm.faces()) {
    std::array<int, 3> tri{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) tri[k++] = index.at(v);
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

}  // namespace

MeshOptions default_mesh_options(double thickness) {
  MeshOptions options;
  options.facet_size = thickness / 3.0;
  return options;
}

double expected_triangles(double boundary_area, const MeshOptions& options) {
  // Measured on the six types at the default options: one triangle per 0.58 r² of boundary.
  return boundary_area / (0.58 * options.facet_size * options.facet_size);
}

TriangleMesh mesh_shell(const Shell& shell, const Box& clip, const MeshOptions& options,
                        const std::function<void(const char*)>& progress) {
  const auto say = [&](const char* stage) {
    if (progress) progress(stage);
  };
  const double h = options.facet_size;
  const double distance = options.facet_distance > 0 ? options.facet_distance : h / 40.0;
  // Mesh the wall in a box a few facets larger than the clip box, so that the rounded edges
  // Mesh_3 makes where the wall meets that box are cut away by the exact clip below.
  const double margin = 4.0 * h;
  const Box big{clip.lo - Vec3::Constant(margin), clip.hi + Vec3::Constant(margin)};
  const auto field = [&](const Vec3& x) { return std::max(shell.wall_field(x), big.signed_distance(x)); };
  // Seed lines are offset by irrational fractions of their spacing: seeds placed
  // symmetrically make Mesh_3 place vertices on the surface's mirror planes, and where such
  // a plane is also a clip plane the cut leaves slivers that round to zero area in an STL.
  const double spacing = 4.0 * h;
  const Box seed_box{big.lo - spacing * Vec3(0.3183, 0.2718, 0.1414), big.hi + Vec3::Constant(spacing)};
  std::vector<Point> seeds;
  for (const LineCrossing& c : line_crossings(field, seed_box, spacing, 1e-3 * distance)) {
    seeds.emplace_back(c.point.x(), c.point.y(), c.point.z());
  }
  if (seeds.empty()) throw Error("the shell does not meet the box: nothing to mesh");

  const CGAL::Bbox_3 bbox(big.lo.x(), big.lo.y(), big.lo.z(), big.hi.x(), big.hi.y(), big.hi.z());
  // Mesh_3 asks for about half of its points again soon after (a segment's ends for its
  // intersection test, then for its intersection): a small memo answers those; the rest come
  // one after another, mostly close together, and one hint serves them.
  Shell::Hint hint;
  FieldMemo memo([&](const Vec3& x) { return std::max(shell.wall_field(x, &hint), big.signed_distance(x)); });
  const SeededDomain domain([&](const Point& p) { return memo(Vec3(p.x(), p.y(), p.z())); }, bbox, 1e-2 * distance,
                            std::move(seeds));
  namespace params = CGAL::parameters;
  const Criteria criteria(params::facet_angle = options.facet_angle, params::facet_size = h,
                          params::facet_distance = distance);
  say("meshing");
  const C3t3 c3t3 =
      CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude(), params::manifold());

  SurfaceMesh sm;
  CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, sm);
  if (sm.number_of_faces() == 0) throw Error("CGAL produced an empty mesh of the shell");
  if (!CGAL::is_closed(sm)) throw Error("CGAL's shell mesh is not closed before clipping");
  PMP::orient_to_bound_a_volume(sm);
  // Symmetric cells put mesh vertices exactly on the clip planes (mirror planes of the
  // surface), where the cut would leave zero-area slivers: move such vertices just outside.
  const double nudge = 1e-2 * h;
  for (auto v : sm.vertices()) {
    Point p = sm.point(v);
    double c[3] = {p.x(), p.y(), p.z()};
    for (int k = 0; k < 3; ++k) {
      if (std::abs(c[k] - clip.lo[k]) < nudge) c[k] = clip.lo[k] - nudge;
      if (std::abs(c[k] - clip.hi[k]) < nudge) c[k] = clip.hi[k] + nudge;
    }
    sm.point(v) = Point(c[0], c[1], c[2]);
  }

  say("clipping");
  const K::Iso_cuboid_3 cuboid(Point(clip.lo.x(), clip.lo.y(), clip.lo.z()),
                               Point(clip.hi.x(), clip.hi.y(), clip.hi.z()));
  PMP::clip(sm, cuboid, params::clip_volume(true));
  // Where a mesh vertex lies on a clip plane the cut leaves zero-area triangles: collapse them.
  PMP::remove_degenerate_faces(sm);
  sm.collect_garbage();

  say("checking");
  if (sm.number_of_faces() == 0) throw Error("the clipped shell mesh is empty");
  if (!CGAL::is_closed(sm)) throw Error("the clipped shell mesh is not closed");
  if (PMP::does_self_intersect(sm)) throw Error("the clipped shell mesh self-intersects");
  if (!PMP::does_bound_a_volume(sm)) throw Error("the clipped shell mesh does not bound a volume");
  if (!PMP::is_outward_oriented(sm)) PMP::reverse_face_orientations(sm);
  return to_triangle_mesh(sm);
}

}  // namespace tpms::surface
