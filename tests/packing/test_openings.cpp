// Openings (packing/openings.hpp) against geometry worked out by hand: a hollow ball of wall
// spheres, closed or with a round hole of known width, and powder inside and outside it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "packing/openings.hpp"

namespace tpms::packing {
namespace {

constexpr double kD = 45e-6;
constexpr double kPi = 3.14159265358979323846;

// Wall spheres of diameter d centred on a sphere of radius rs (golden-angle spiral, about 0.5 d
// apart, so no gap between neighbours), less those within the polar angle `hole` of +z.
WallSpheres hollow_ball(double rs, double hole) {
  WallSpheres w;
  const int n = static_cast<int>(4.0 * kPi * rs * rs / (0.25 * kD * kD));
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / n, r = std::sqrt(1.0 - z * z), phi = golden * k;
    if (std::acos(z) < hole) continue;
    w.x.push_back(rs * Vec3(r * std::cos(phi), r * std::sin(phi), z));
    w.radius.push_back(0.5 * kD);
  }
  return w;
}

const surface::Box kBox{Vec3::Constant(-12 * kD), Vec3::Constant(12 * kD)};
// Powder inside the ball: at its centre, 3 d_p from it, and touching its wall (5 d_p from the
// centre: its own clearance is half a diameter, less than any hole's, so only its pocket's
// core tells its exit), and one sphere between the ball and the box.
const std::vector<Vec3> kInside{Vec3::Zero(),       Vec3(3 * kD, 0, 0), Vec3(0, -2 * kD, -2 * kD),
                                Vec3(0, 0, 3 * kD), Vec3(0, 5 * kD, 0), Vec3(0, 0, -5 * kD)};
const Vec3 kOutside(10 * kD, 10 * kD, -10 * kD);

TEST(Openings, PowderInAClosedBallIsSealedAndPowderOutsideItIsOpen) {
  std::vector<Vec3> trapped = kInside;
  trapped.push_back(kOutside);
  const std::vector<double> w = exit_widths(kBox, hollow_ball(6 * kD, 0.0), trapped, 0.25 * kD);
  for (std::size_t i = 0; i < kInside.size(); ++i) EXPECT_LT(w[i], kD) << "sphere " << i;
  EXPECT_TRUE(std::isinf(w.back()));
}

TEST(Openings, AHoleGivesThePowderBehindItTheHolesWidth) {
  // The rim's wall centres lie on a circle of radius rs sin(hole): the gap across the hole
  // between their surfaces is 2 rs sin(hole) - d, here 4 d_p (a little more: the last
  // spiral points left stand at polar angles just above `hole`, up to 0.5 d further out).
  // The grid finds it to within two voxels h (its voxel centres miss the hole's axis by up to
  // 0.7 h, and the path steps from face to face).
  const double rs = 6 * kD, gap = 4 * kD;
  const double hole = std::asin((gap + kD) / (2.0 * rs));
  std::vector<Vec3> trapped = kInside;
  trapped.push_back(kOutside);
  OpeningsGrid grid;
  const double h = 0.25 * kD;
  const std::vector<double> w = exit_widths(kBox, hollow_ball(rs, hole), trapped, h, &grid);
  EXPECT_EQ(grid.n[0], 96);
  for (std::size_t i = 0; i < kInside.size(); ++i) {
    EXPECT_GT(w[i], gap - 2 * h) << "sphere " << i;
    EXPECT_LT(w[i], gap + 0.5 * kD + 2 * h) << "sphere " << i;
    EXPECT_EQ(w[i], w[0]) << "one pocket, one exit: sphere " << i;
  }
  EXPECT_TRUE(std::isinf(w.back()));
  // A hole half as wide holds the powder behind half the width.
  const double narrow = std::asin((0.5 * gap + kD) / (2.0 * rs));
  const std::vector<double> v = exit_widths(kBox, hollow_ball(rs, narrow), kInside, 0.25 * kD);
  for (const double x : v) {
    EXPECT_GT(x, 0.5 * gap - 2 * h);
    EXPECT_LT(x, 0.5 * gap + 0.5 * kD + 2 * h);
  }
  // A finer grid finds the width closer.
  const std::vector<double> fine = exit_widths(kBox, hollow_ball(rs, hole), kInside, 0.5 * h);
  EXPECT_GT(fine[0], w[0]);
  EXPECT_GT(fine[0], gap - h);
  EXPECT_LT(fine[0], gap + 0.5 * kD + h);
}

TEST(Openings, NoWallMeansEverySphereIsOpen) {
  const std::vector<double> w = exit_widths(kBox, WallSpheres{}, kInside, 0.5 * kD);
  for (const double x : w) EXPECT_TRUE(std::isinf(x));
}

}  // namespace
}  // namespace tpms::packing
