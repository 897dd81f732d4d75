// Arrays of cells (PHYSICS.md §5.7): every present sphere is counted in exactly one cell,
// retention_cells.csv gives back the counts it was written from, and an array loses powder
// only through its outer faces, not through the faces between its cells; its SDF wall is the
// same in every cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "common/splitmix.hpp"
#include "dem/simulation.hpp"
#include "dem_test_support.hpp"
#include "evacuation/cell_retention.hpp"
#include "evacuation/evacuation_setup.hpp"

namespace tpms::evacuation {
namespace {

constexpr double kL = 1e-3;  // cell edge: the array's first cell is [-a, a]^3, a = 0.5 mm

TEST(ArrayCells, EveryCentreInTheArrayIsInExactlyOneCellFacesIncluded) {
  const ArrayCells cells(kL, {3, 2, 4});
  ASSERT_EQ(cells.size(), 24);
  // Centres on a lattice of eighths of a cell, the faces between cells and the outer faces
  // included: the cell is floor((x − lo)/L) along each axis, the outer hi face the last cell's.
  const double a = 0.5 * kL;
  std::vector<int> seen(24, 0);
  for (int ix = 0; ix <= 24; ++ix)
    for (int iy = 0; iy <= 16; ++iy)
      for (int iz = 0; iz <= 32; ++iz) {
        const Vec3 x(-a + ix * kL / 8, -a + iy * kL / 8, -a + iz * kL / 8);
        const int c = cells.of(x);
        ASSERT_GE(c, 0);
        ASSERT_LT(c, 24);
        const std::array<int, 3> want{std::min(ix / 8, 2), std::min(iy / 8, 1), std::min(iz / 8, 3)};
        ASSERT_EQ(cells.index(c), want) << x.transpose();
        ++seen[static_cast<std::size_t>(c)];
      }
  for (int c = 0; c < 24; ++c) EXPECT_GT(seen[static_cast<std::size_t>(c)], 0) << cells.label(c);
  EXPECT_EQ(cells.label(cells.of(Vec3(1.6e-3, 0.6e-3, 3.4e-3))), "cell_2_1_3");
  EXPECT_EQ(cells.label(0), "cell_0_0_0");
}

TEST(ArrayCells, CountsSkipTheWallAndAddUpToThePresentPowder) {
  const ArrayCells cells(kL, {2, 1, 2});
  dem::Snapshot s;
  const std::vector<Vec3> at{{0, 0, 0},      {0.6e-3, 0, 0},           {0.5e-3, 0, 0},
                             {0, 0, 0.7e-3}, {1.2e-3, 0.1e-3, 1.4e-3}, {0.1e-3, 0, 0.1e-3}};
  for (std::size_t k = 0; k < at.size(); ++k) {
    s.id.push_back(static_cast<std::int64_t>(k + 1));
    s.x.push_back(at[k]);
    s.frozen.push_back(k == 5);  // a wall sphere, not powder
  }
  EXPECT_EQ(cells.count(s), (std::vector<std::int64_t>{1, 2, 1, 1}));
}

TEST(CellRetention, TheFileGivesBackTheCountsItWasWrittenFrom) {
  const ArrayCells cells(kL, {2, 2, 1});
  const std::vector<CellCountRow> rows{{0, 0.0, {1234, 1301, 999, 7}},
                                       {300, 0.165, {1000, 1302, 0, 7}},
                                       {600, 0.33, {3, 2500, 0, 1}}};  // a cell fed from above: 192 %
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "tpms_cell_retention_test.csv";
  write_cell_retention(path, cells, rows);
  const std::vector<CellCountRow> back = read_cell_retention(path, cells, rows.front().count);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    EXPECT_EQ(back[r].step, rows[r].step);
    EXPECT_NEAR(back[r].t_norm, rows[r].t_norm, 1e-6);
    EXPECT_EQ(back[r].count, rows[r].count);
  }
  write_cell_retention(path, cells, back);
  EXPECT_EQ(read_cell_retention(path, cells, rows.front().count)[2].count, rows[2].count);
  // A cell that started empty reads "nan" and gives back no count.
  const std::vector<CellCountRow> empty_start{{0, 0.0, {5, 0, 1, 1}}, {300, 0.165, {3, 2, 1, 0}}};
  write_cell_retention(path, cells, empty_start);
  {
    std::ifstream in(path);
    std::string header, first, second;
    std::getline(in, header), std::getline(in, first), std::getline(in, second);
    EXPECT_EQ(second, "300,0.165000,60.000000,nan,100.000000,0.000000");
  }
  EXPECT_EQ(read_cell_retention(path, cells, empty_start.front().count)[1].count,
            (std::vector<std::int64_t>{3, 0, 1, 0}));
  // The file of another array is refused.
  EXPECT_THROW(read_cell_retention(path, ArrayCells(kL, {4, 1, 1}), {1, 1, 1, 1}), Error);
  std::filesystem::remove(path);
}

TEST(CellRetention, AnArrayLosesPowderOnlyThroughItsOuterFaces) {
  // The removal box of a 2 x 1 x 2 array as the evacuation sets it up; no gravity, no walls.
  // Spheres crossing the faces between cells at 1 m/s stay (and change cell); those crossing
  // an outer face go.
  config::SceneConfig c;
  c.shell.cell_size = kL;
  c.shell.cells = {2, 1, 2};
  dem::SimulationConfig config = simulation_config(c, 1);
  config.gravity = Vec3::Zero();
  const double a = 0.5 * kL, R = dem::test::kRadius, gap = 10e-6;
  const std::vector<dem::ParticleInit> init{
      {1, Vec3(a - gap, 0, 0), R, false, Vec3(1, 0, 0)},                   // x = a: between cells (0,0,0) and (1,0,0)
      {2, Vec3(0, 0, a - gap), R, false, Vec3(0, 0, 1)},                   // z = a: between (0,0,0) and (0,0,1)
      {3, Vec3(a + gap, 0, 1.5 * kL - 0.2e-3), R, false, Vec3(-1, 0, 0)},  // back into (0,0,1)
      {4, Vec3(1.5 * kL - gap, 0, 0), R, false, Vec3(1, 0, 0)},            // the outer face x = 3a
      {5, Vec3(0, a - gap, kL), R, false, Vec3(0, 1, 0)},                  // the outer face y = a
      {6, Vec3(kL, 0, 1.5 * kL - gap), R, false, Vec3(0, 0, 1)},           // the outer face z = 3a
      {7, Vec3(-a + gap, 0, 0), R, false, Vec3(-1, 0, 0)},                 // the outer face x = −a
  };
  dem::Simulation sim(init, config);
  const ArrayCells cells(kL, c.shell.cells);
  EXPECT_EQ(cells.count(sim.snapshot()), (std::vector<std::int64_t>{3, 1, 1, 2}));
  sim.step(20);  // 20 µm: every sphere has crossed its face
  const dem::Snapshot s = sim.snapshot();
  std::vector<std::int64_t> present;
  for (std::size_t k = 0; k < s.id.size(); ++k)
    if (!s.frozen[k]) present.push_back(s.id[k]);
  std::sort(present.begin(), present.end());
  EXPECT_EQ(present, (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(sim.removed_count(), 4);
  EXPECT_EQ(cells.count(s), (std::vector<std::int64_t>{0, 1, 2, 0}));
}

TEST(CellRetention, TheSdfWallOfAnArrayIsTheSameInEveryCell) {
  // The shell of a 2 x 1 x 1 array meshed over the array's box and turned into the SDF grid:
  // at points in and near the wall of the first cell, the second cell's grid one cell along x
  // gives the same distance, within the meshing tolerance (Mesh_3 meshes each cell anew;
  // surface::default_mesh_options: facets of a third of the thickness, within 1/40 of that).
  config::SceneConfig c;
  c.shell.type = surface::TpmsType::SchwarzP;
  c.shell.cell_size = 16 * 45e-6;
  c.shell.thickness = 2 * 45e-6;
  c.shell.cells = {2, 1, 1};
  c.diameter = 45e-6;
  c.run.wall = config::WallKind::Sdf;
  const surface::Shell shell = surface::make_shell(c.shell);
  const auto grid = shell_sdf_grid(c, shell.c2(), shell.c3());
  surface::SdfGrid::Accessor at = grid->accessor();
  const double L = c.shell.cell_size, a = 0.5 * L;
  int compared = 0;
  double worst = 0.0;
  for (std::uint64_t k = 0; k < 20000; ++k) {
    // Away from the array's outer faces, where each cell's mesh is clipped.
    const Vec3 x = Vec3::Constant(-a) + L * (0.1 * Vec3::Ones() + 0.8 * unit_cube_point(5, k));
    const surface::SdfSample here = at.sample(x), there = at.sample(x + Vec3(L, 0, 0));
    if (!here.in_band || !there.in_band) continue;
    ++compared;
    worst = std::max(worst, std::abs(here.distance - there.distance));
  }
  std::printf("%d points in the band: the cells' distances differ by %.3f um at most\n", compared, worst * 1e6);
  EXPECT_GT(compared, 1000);
  // Each cell's facets lie within the facet distance of the surface (Mesh_3's bound), so two
  // cells' meshes differ by at most twice it (1.5 um here, 0.033 d_p).
  EXPECT_LT(worst, 2.0 * c.shell.thickness / 3.0 / 40.0);
}

TEST(CellRetention, ThePeriodicSdfWallIsTheRepeatingShellUpToTheFaces) {
  // One cell periodic in x (PHYSICS.md §5.9): its shell is meshed past the x faces, so within a
  // tenth of a cell of them its grid gives the distances of the centre cell of a 3 x 1 x 1
  // array, whose mesh is clipped a cell away. Within 0.03 L of a cell face two meshes differ
  // more than elsewhere (the array's own cells 0 and 1 there by up to 1.4 um; the periodic
  // cell's 1.9 um, 0.04 d_p, against 0.4 um farther in), so the bound is three facet
  // distances, not two.
  config::SceneConfig c;
  c.shell.type = surface::TpmsType::SchwarzP;
  c.shell.cell_size = 16 * 45e-6;
  c.shell.thickness = 2 * 45e-6;
  c.shell.periodic = {true, false, false};
  c.diameter = 45e-6;
  c.run.wall = config::WallKind::Sdf;
  const surface::Shell shell = surface::make_shell(c.shell);
  const auto periodic = shell_sdf_grid(c, shell.c2(), shell.c3());
  config::SceneConfig wide = c;
  wide.shell.periodic = {false, false, false};
  wide.shell.cells = {3, 1, 1};
  const auto reference = shell_sdf_grid(wide, shell.c2(), shell.c3());
  surface::SdfGrid::Accessor at = periodic->accessor(), ref = reference->accessor();
  const double L = c.shell.cell_size, a = 0.5 * L;
  int compared = 0;
  double worst = 0.0;
  for (std::uint64_t k = 0; k < 40000; ++k) {
    const Vec3 u = unit_cube_point(7, k);
    const Vec3 x(-a + L * u.x(), -a + L * (0.1 + 0.8 * u.y()), -a + L * (0.1 + 0.8 * u.z()));
    if (std::min(x.x() + a, a - x.x()) > 0.1 * L) continue;
    const surface::SdfSample here = at.sample(x), there = ref.sample(x + Vec3(L, 0, 0));
    if (!here.in_band || !there.in_band) continue;
    ++compared;
    worst = std::max(worst, std::abs(here.distance - there.distance));
  }
  std::printf("%d points in the band within L/10 of the periodic faces: %.3f um at most from the array's centre cell\n",
              compared, worst * 1e6);
  EXPECT_GT(compared, 1000);
  EXPECT_LT(worst, 3.0 * c.shell.thickness / 3.0 / 40.0);
}

}  // namespace
}  // namespace tpms::evacuation
