// Carving (PHYSICS.md §5.2): wall spheres in the band, the kept side trapped, the other deleted;
// wall spheres out of every trapped sphere's reach dropped, and only those.
#include <gtest/gtest.h>

#include "packing/carve.hpp"
#include "packing/random_bed.hpp"
#include "surface/shell_spec.hpp"

namespace tpms::packing {
namespace {

constexpr double kD = 45e-6;

surface::ShellSpec small_cell(surface::TpmsType type, surface::ShellKind kind) {
  surface::ShellSpec s;
  s.type = type;
  s.kind = kind;
  s.cell_size = 24 * kD;
  s.thickness = 4 * kD;
  return s;
}

TEST(Carve, EverySphereGetsTheRoleOfWhereItsCentreLies) {
  for (const auto kind : {surface::ShellKind::LevelSet, surface::ShellKind::Distance}) {
    for (const auto side : {surface::Region::SideA, surface::Region::SideB}) {
      const surface::ShellSpec spec = small_cell(surface::TpmsType::SchwarzP, kind);
      const surface::Shell shell = surface::make_shell(spec);
      BedOptions o;
      o.box = surface::clip_box(spec);
      const Bed bed = pack_random_bed(o);
      const CarvedBed c = carve(bed.centres, kD, shell, side);
      const CarveCounts& n = c.counts;
      std::printf("%s side %c: %zu trapped, %zu wall, %zu dropped, %zu deleted\n",
                  std::string(surface::shell_kind_name(kind)).c_str(), side == surface::Region::SideA ? 'A' : 'B',
                  n.trapped, n.wall, n.wall_dropped, n.deleted);
      EXPECT_EQ(n.trapped + n.wall + n.wall_dropped + n.deleted, bed.centres.size());
      EXPECT_EQ(c.centres.size(), n.trapped + n.wall);
      EXPECT_GT(n.wall_dropped, 0u);  // a 4 d_p wall has a core no trapped sphere reaches
      std::vector<std::uint8_t> listed(bed.centres.size(), 0);
      for (std::size_t k = 0; k < c.centres.size(); ++k) {
        const std::size_t i = static_cast<std::size_t>(c.ids[k] - 1);
        ASSERT_EQ(c.centres[k], bed.centres[i]);
        listed[i] = 1;
        const surface::Region r = shell.classify(c.centres[k]);
        EXPECT_EQ(c.roles[k] == Role::Trapped, k < n.trapped);
        EXPECT_EQ(r, c.roles[k] == Role::Trapped ? side : surface::Region::Wall);
      }
      // What is not listed was deleted (other side) or is wall out of reach of the kept side.
      for (std::size_t i = 0; i < bed.centres.size(); ++i) {
        if (listed[i]) continue;
        const surface::Region r = shell.classify(bed.centres[i]);
        EXPECT_NE(r, side);
        if (r == surface::Region::Wall) {
          // Deeper than the reach below the kept side's face: no trapped centre within 2 d_p.
          EXPECT_GE(shell.side_distance(bed.centres[i], side, 10 * kD), wall_reach(kD));
          for (std::size_t k = 0; k < n.trapped; ++k)
            ASSERT_GT((c.centres[k] - bed.centres[i]).norm(), wall_reach(kD) - 1e-12);
        }
      }
    }
  }
}

TEST(Carve, AnArrayIsCarvedInEveryCellAsItsFirstCellIs) {
  // The bed of a 2 x 1 x 2 array, carved whole, gives every sphere the role its centre has
  // when moved by whole cells into the first cell and carved there (the surface is periodic):
  // the kept side, the wall and the dropped core in every cell, none favoured.
  // Cells of 16 d_p with a 2 d_p shell: a bed of 19 000 spheres (the test's time is the
  // distance shell's classification).
  const auto array_cell = [](surface::TpmsType type, surface::ShellKind kind) {
    surface::ShellSpec spec = small_cell(type, kind);
    spec.cell_size = 16 * kD;
    spec.thickness = 2 * kD;
    spec.cells = {2, 1, 2};
    return spec;
  };
  BedOptions o;
  o.box = surface::clip_box(array_cell(surface::TpmsType::SchwarzP, surface::ShellKind::LevelSet));
  const Bed bed = pack_random_bed(o);  // one bed: the box is the same for every type and kind
  for (const auto type : {surface::TpmsType::SchwarzP, surface::TpmsType::Gyroid}) {
    for (const auto kind : {surface::ShellKind::LevelSet, surface::ShellKind::Distance}) {
      const surface::ShellSpec spec = array_cell(type, kind);
      const surface::Shell shell = surface::make_shell(spec);
      const CarvedBed whole = carve(bed.centres, kD, shell, surface::Region::SideA);
      const double L = spec.cell_size, a = 0.5 * L;
      std::vector<Vec3> folded = bed.centres;
      std::vector<int> cell_of(bed.centres.size());
      for (std::size_t i = 0; i < folded.size(); ++i) {
        const int cx = folded[i].x() >= a ? 1 : 0, cz = folded[i].z() >= a ? 1 : 0;
        cell_of[i] = cx + 2 * cz;
        folded[i] -= L * Vec3(cx, 0, cz);
      }
      const CarvedBed first = carve(folded, kD, shell, surface::Region::SideA);
      ASSERT_EQ(whole.counts.trapped, first.counts.trapped);
      ASSERT_EQ(whole.counts.wall, first.counts.wall);
      ASSERT_EQ(whole.counts.wall_dropped, first.counts.wall_dropped);
      std::vector<int> role_whole(bed.centres.size(), -1), role_first(bed.centres.size(), -1);
      for (std::size_t k = 0; k < whole.ids.size(); ++k)
        role_whole[whole.ids[k] - 1] = static_cast<int>(whole.roles[k]);
      for (std::size_t k = 0; k < first.ids.size(); ++k)
        role_first[first.ids[k] - 1] = static_cast<int>(first.roles[k]);
      EXPECT_EQ(role_whole, role_first);
      // Each cell holds a quarter of the trapped spheres, within the bed's noise.
      std::vector<double> trapped(4, 0.0);
      for (std::size_t k = 0; k < whole.counts.trapped; ++k) trapped[cell_of[whole.ids[k] - 1]] += 1.0;
      for (double n : trapped)
        EXPECT_NEAR(n, 0.25 * static_cast<double>(whole.counts.trapped),
                    0.1 * static_cast<double>(whole.counts.trapped))
            << surface::type_name(type) << " " << surface::shell_kind_name(kind);
    }
  }
}

TEST(Carve, SideDistanceIsTheDepthBelowTheFace) {
  // Distance shell: a wall point at signed distance s from f = 0 lies s + t/2 below side A's
  // face and t/2 − s below side B's.
  const surface::ShellSpec spec = small_cell(surface::TpmsType::SchwarzP, surface::ShellKind::Distance);
  const surface::Shell shell = surface::make_shell(spec);
  // On the line y = a, z = 0, f = cos x̄ (ȳ = 0, z̄ = −π) and ∇f ∥ x: f = 0 at x = a/2.
  const double a = 0.5 * spec.cell_size;
  double lo = 0.0, hi = a;
  const auto f = [&](double x) { return shell.tpms().value(Vec3(x, a, 0.0)); };
  ASSERT_LT(f(lo) * f(hi), 0.0);
  for (int k = 0; k < 100; ++k) ((f(lo) < 0) == (f(0.5 * (lo + hi)) < 0) ? lo : hi) = 0.5 * (lo + hi);
  const double x0 = 0.5 * (lo + hi);
  for (double s : {-1.5 * kD, 0.0, 1.0 * kD}) {
    const Vec3 p(x0 + s * (f(x0 + 1e-7) > f(x0) ? 1.0 : -1.0), a, 0.0);
    EXPECT_EQ(shell.classify(p), surface::Region::Wall);
    const double expected_a = s + 2 * kD, expected_b = 2 * kD - s;
    EXPECT_NEAR(shell.side_distance(p, surface::Region::SideA, 10 * kD), expected_a, 1e-3 * kD);
    EXPECT_NEAR(shell.side_distance(p, surface::Region::SideB, 10 * kD), expected_b, 1e-3 * kD);
  }
}

}  // namespace
}  // namespace tpms::packing
