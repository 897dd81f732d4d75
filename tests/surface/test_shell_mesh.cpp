// For every type and both shell kinds, at the default resolution, on an eighth of the
// full-scale cell: the STL written is closed and bounds a volume, its volume matches a
// Monte-Carlo estimate of the band inside that box within 1 %, and the SDF grid built from it
// matches the analytic distance to the shell (within voxel/2) and its normal (within 5°) away
// from the box's faces.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "surface/level_set_distance.hpp"
#include "surface/shell_mesher.hpp"
#include "surface/shell_sdf.hpp"
#include "surface/shell_spec.hpp"
#include "surface/stl.hpp"
#include "surface/volume_fractions.hpp"

using namespace tpms;
using namespace tpms::surface;
namespace fs = std::filesystem;

namespace {

constexpr double kDp = 45e-6;

// Each undirected edge is used by exactly two triangles, once in each direction.
bool closed_and_consistently_oriented(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (++directed[{t[k], t[(k + 1) % 3]}] > 1) return false;
    }
  }
  for (const auto& [edge, count] : directed) {
    if (!directed.count({edge.second, edge.first})) return false;
  }
  return true;
}

// The exact signed distance to the (unclipped) wall, negative inside, with the unit normal
// pointing away from the wall; `ambiguous` where the nearest boundary point is not unique
// to within `tie` (the wall's mid-surface, where the normal flips).
struct Exact {
  double distance;
  Vec3 normal;
  bool ambiguous;
};

Exact exact_wall_distance(const Shell& shell, const Vec3& x, double tie) {
  const Tpms& t = shell.tpms();
  std::vector<std::pair<double, Vec3>> boundary;  // (unsigned distance, foot)
  if (shell.kind() == ShellKind::Distance) {
    const LevelSetDistance d = distance_to_level_set(t, 0.0, x, 1.0);
    const double half = 0.5 * shell.nominal_thickness();
    // Inside or outside, the nearest wall boundary lies away from the mid-surface f = 0.
    return {std::abs(d.distance) - half, (x - d.foot).normalized(), std::abs(d.distance) < tie};
  }
  const double hi = std::max(shell.c2(), shell.c3()), lo = std::min(shell.c2(), shell.c3());
  const LevelSetDistance dh = distance_to_level_set(t, hi, x, 1.0);
  const LevelSetDistance dl = distance_to_level_set(t, lo, x, 1.0);
  if (dh.distance > 0) return {dh.distance, (x - dh.foot).normalized(), false};
  if (dl.distance < 0) return {-dl.distance, (x - dl.foot).normalized(), false};
  const double a = -dh.distance, b = dl.distance;  // inside: distances to both edges
  const Vec3 n = a < b ? (dh.foot - x).normalized() : (dl.foot - x).normalized();
  return {-std::min(a, b), n, std::abs(a - b) < tie};
}

struct Case {
  TpmsType type;
  ShellKind kind;
};

std::string case_name(const testing::TestParamInfo<Case>& info) {
  return std::string(type_name(info.param.type)) + "_" + std::string(shell_kind_name(info.param.kind));
}

class ShellMesh : public testing::TestWithParam<Case> {};

TEST_P(ShellMesh, StlIsClosedMatchesBandVolumeAndSdfMatchesDistance) {
  ShellSpec spec;
  spec.type = GetParam().type;
  spec.kind = GetParam().kind;
  const Shell shell = make_shell(spec);
  // An eighth of the cell, [-a, 0]^3: the same surface at the same resolution, an eighth of
  // the meshing (the whole cell at this resolution took 23-116 s per case).
  const Box whole = clip_box(spec);
  const Box cell{whole.lo, 0.5 * (whole.lo + whole.hi)};
  const MeshOptions options = default_mesh_options(spec.thickness);  // the default resolution
  const TriangleMesh mesh = mesh_shell(shell, cell, options);

  const fs::path stl = fs::temp_directory_path() / ("tpms_test_" + case_name({GetParam(), 0}) + ".stl");
  write_binary_stl(stl, mesh, "test");
  const TriangleMesh read = read_binary_stl(stl);
  fs::remove(stl);
  ASSERT_EQ(read.triangles.size(), mesh.triangles.size());
  EXPECT_TRUE(closed_and_consistently_oriented(read));
  ASSERT_GT(read.volume(), 0.0);

  const VolumeFractions mc = volume_fractions(shell, cell, 160, 2026);
  const double band_volume = mc.wall * cell.volume();
  EXPECT_NEAR(read.volume() / band_volume, 1.0, 0.01)
      << "mesh " << read.volume() * 1e9 << " mm3, Monte Carlo " << band_volume * 1e9 << " mm3";

  const ShellSdfOptions sdf_options;  // the defaults: 10 µm voxels, band ±d_p
  const double voxel = sdf_options.voxel, half_width = sdf_options.half_width;
  const double clip_margin = std::max(half_width, 2 * options.facet_size);
  // The refinement the SDF is built from stays closed and oriented, and bounds the band too.
  const TriangleMesh fine = refine_towards_shell(mesh, shell, cell, sdf_options.max_turn, sdf_options.max_levels);
  EXPECT_TRUE(closed_and_consistently_oriented(fine));
  EXPECT_NEAR(fine.volume() / band_volume, 1.0, 0.01);
  RefinementStats refinement;
  const SdfGrid grid = shell_sdf(mesh, shell, cell, sdf_options, &refinement);
  SdfGrid::Accessor acc = grid.accessor();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(cell.lo.x(), cell.hi.x());
  int tested = 0, normals = 0;
  double worst_distance = 0.0, worst_angle = 0.0;
  while (tested < 2000) {
    const Vec3 x(u(rng), u(rng), u(rng));
    if (std::abs(shell.wall_field(x)) > half_width) continue;  // |g| ≤ true distance
    const Exact e = exact_wall_distance(shell, x, 3 * voxel);
    // Away from the clip: the cell's faces are farther than the wall surface by more than the
    // band and two facets (the clip's sharp edges are cut through facets of that size).
    if (std::abs(e.distance) > half_width - voxel) continue;
    if (-cell.signed_distance(x) < std::abs(e.distance) + clip_margin) continue;
    const SdfSample s = acc.sample(x);
    ASSERT_TRUE(s.in_band);
    worst_distance = std::max(worst_distance, std::abs(s.distance - e.distance));
    if (!e.ambiguous) {
      const double angle = std::acos(std::clamp(s.normal.dot(e.normal), -1.0, 1.0));
      worst_angle = std::max(worst_angle, angle * 180 / M_PI);
      ++normals;
    }
    ++tested;
  }
  std::printf(
      "%s: %zu triangles, volume %.5f of Monte Carlo; SDF (%zu voxels, mesh refined "
      "%d level(s)): worst distance error %.2f um, worst normal error %.2f deg over %d\n",
      case_name({GetParam(), 0}).c_str(), mesh.triangles.size(), read.volume() / band_volume, grid.active_voxels(),
      refinement.levels, worst_distance * 1e6, worst_angle, normals);
  EXPECT_LT(worst_distance, voxel / 2) << "worst distance error " << worst_distance * 1e6 << " um";
  EXPECT_GT(normals, 1000);
  EXPECT_LT(worst_angle, 5.0) << "worst normal error " << worst_angle << " deg";
  // Far from the wall the grid says so, with a defined answer.
  const SdfSample far = acc.sample(Vec3(1.0, 1.0, 1.0));
  EXPECT_FALSE(far.in_band);
  EXPECT_EQ(far.distance, half_width);
  EXPECT_EQ(far.normal, Vec3::Zero());
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (TpmsType t : kAllTypes) {
    for (ShellKind k : {ShellKind::LevelSet, ShellKind::Distance}) cases.push_back({t, k});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllTypesBothKinds, ShellMesh, testing::ValuesIn(all_cases()), case_name);

}  // namespace
