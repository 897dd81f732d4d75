// Shell levels and thickness (PHYSICS.md §4): the paper's closed-form C2 for Schwarz-P and the
// Gyroid, the mean-thickness calibration for all six types, and the distance band's
// uniform thickness.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "surface/level_set_calibration.hpp"
#include "surface/shell_spec.hpp"
#include "surface/shell_thickness.hpp"
#include "surface/surface_samples.hpp"

using namespace tpms;
using namespace tpms::surface;

namespace {
constexpr double kDp = 45e-6;
constexpr double kL = 100 * kDp;

ShellSpec paper_cell(TpmsType type, ShellKind kind, std::optional<Calibration> calibration = std::nullopt) {
  ShellSpec spec;
  spec.type = type;
  spec.cell_size = kL;
  spec.thickness = 4 * kDp;
  spec.kind = kind;
  spec.calibration = calibration;
  return spec;
}

ThicknessStats measure(const Shell& shell) {
  const Box cell = cell_array_box(kL, {1, 1, 1});
  const auto samples = sample_surface(shell.tpms(), 0.0, cell, kL / 64);
  return thickness_stats(local_thickness(shell, samples), samples);
}
}  // namespace

TEST(PaperLevels, ReproduceThePapersC2AtHundredParticleDiameters) {
  const auto p = paper_levels(TpmsType::SchwarzP, kL, 4 * kDp);
  const auto g = paper_levels(TpmsType::Gyroid, kL, 4 * kDp);
  ASSERT_TRUE(p && g);
  EXPECT_NEAR(p->c2, 0.1253, 5e-5);
  EXPECT_NEAR(p->c3, -0.1253, 5e-5);
  EXPECT_NEAR(g->c2, -0.1772, 5e-5);
  EXPECT_NEAR(g->c3, 0.1772, 5e-5);
  EXPECT_FALSE(paper_levels(TpmsType::IWP, kL, 4 * kDp));
}

TEST(PaperLevels, ThicknessIsExactAlongThePapersLine) {
  // Appendix A: along x = a, y = 0 the Schwarz-P band spans exactly t in z.
  const Shell shell = make_shell(paper_cell(TpmsType::SchwarzP, ShellKind::LevelSet, Calibration::Paper));
  const auto g = [&](const Vec3& x) { return shell.wall_field(x); };
  // f = cos z̄ on that line: zero at z̄ = −3π/2, i.e. z = −a/2.
  const Vec3 p(kL / 2, 0.0, -kL / 4);
  const double up = first_exit_along(g, p, Vec3::UnitZ(), kDp / 16, kL / 4);
  const double down = first_exit_along(g, p, -Vec3::UnitZ(), kDp / 16, kL / 4);
  EXPECT_NEAR(up + down, 4 * kDp, 1e-3 * kDp);
}

TEST(MeanThicknessLevels, GiveTheRequestedMeanThicknessForEveryType) {
  for (TpmsType type : kAllTypes) {
    const Shell shell = make_shell(paper_cell(type, ShellKind::LevelSet, Calibration::MeanThickness));
    EXPECT_GT(shell.c2(), 0.0);
    EXPECT_LT(shell.c3(), 0.0);
    const ThicknessStats t = measure(shell);
    EXPECT_NEAR(t.mean, 4 * kDp, 0.005 * 4 * kDp) << type_name(type);
    EXPECT_LT(t.min, t.mean) << type_name(type);  // a level-set band is not uniformly thick
    EXPECT_GT(t.max, t.mean) << type_name(type);
  }
}

TEST(DistanceBand, IsWithinFivePercentOfTheRequestEverywhereSampled) {
  for (TpmsType type : kAllTypes) {
    const ThicknessStats t = measure(make_shell(paper_cell(type, ShellKind::Distance)));
    EXPECT_GT(t.samples, 5000u);
    EXPECT_GT(t.min, 0.95 * 4 * kDp) << type_name(type);
    EXPECT_LT(t.max, 1.05 * 4 * kDp) << type_name(type);
  }
}

TEST(ShellSpec, RefusesThicknessesOutsideTheAllowedRange) {
  ShellSpec spec;
  spec.thickness = 0.0;
  EXPECT_THROW(validate(spec), Error);
  spec.thickness = -1e-4;
  EXPECT_THROW(validate(spec), Error);
  spec.thickness = spec.cell_size / 4;
  EXPECT_THROW(validate(spec), Error);
  spec.thickness = spec.cell_size / 6;
  EXPECT_NO_THROW(validate(spec));
  EXPECT_THROW(parse_cells("2x2"), Error);
  EXPECT_EQ(parse_cells("2x3x1"), (std::array<int, 3>{2, 3, 1}));
}

TEST(ShellSpec, ClassifiesWallAndBothSides) {
  const Shell shell = make_shell(paper_cell(TpmsType::SchwarzP, ShellKind::LevelSet));
  EXPECT_EQ(shell.classify(Vec3::Zero()), Region::SideA);                 // f = −3
  EXPECT_EQ(shell.classify(Vec3::Constant(kL / 2)), Region::SideB);       // f = +3
  EXPECT_EQ(shell.classify(Vec3(kL / 4, kL / 4, kL / 4)), Region::Wall);  // f = 0
}
