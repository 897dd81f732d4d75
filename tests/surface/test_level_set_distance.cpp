// The distance band uses a true Euclidean distance to f = 0: checked against a brute-force
// minimum over a dense cloud of surface points, and shown to differ from f/|∇f|.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "surface/level_set_distance.hpp"
#include "surface/surface_samples.hpp"

using namespace tpms;
using namespace tpms::surface;

TEST(LevelSetDistance, EqualsBruteForceMinimumOverSurfacePoints) {
  constexpr double L = 4.5e-3;
  for (TpmsType type : kAllTypes) {
    const Tpms t(type, L);
    const std::vector<SurfaceSample> coarse = sample_surface(t, 0.0, cell_array_box(L, {1, 1, 1}), L / 16);
    std::mt19937 rng(11);
    std::uniform_int_distribution<std::size_t> pick(0, coarse.size() - 1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst_shortcut_error = 0.0;
    for (int tested = 0; tested < 25; ++tested) {
      // A point 60–180 µm off the surface, in a random direction off the normal.
      const SurfaceSample& s = coarse[pick(rng)];
      const Vec3 jitter(u(rng), u(rng), u(rng));
      const Vec3 x = s.point + (120e-6 + 60e-6 * u(rng)) * (s.normal + 0.5 * jitter).normalized();
      const LevelSetDistance d = distance_to_level_set(t, 0.0, x, 1.0);
      ASSERT_TRUE(d.exact);
      // Brute force: the nearest of a dense cloud of surface points (8 µm lines) around x;
      // the cloud overestimates by < 1 µm at these distances, the projection never does.
      const Box around{x - Vec3::Constant(250e-6), x + Vec3::Constant(250e-6)};
      double brute = std::numeric_limits<double>::infinity();
      for (const SurfaceSample& c : sample_surface(t, 0.0, around, 8e-6)) {
        brute = std::min(brute, (c.point - x).norm());
      }
      EXPECT_LE(std::abs(d.distance), brute + 1e-9) << type_name(type);
      EXPECT_GT(std::abs(d.distance), brute - 1e-6) << type_name(type);
      EXPECT_NEAR(t.value(d.foot), 0.0, 1e-9);
      Vec3 g;
      const double f = t.value_and_gradient(x, g);
      worst_shortcut_error = std::max(worst_shortcut_error, std::abs(std::abs(f) / g.norm() - brute));
    }
    // f/|∇f| is off by more than twice this test's tolerance: it would not pass for it.
    EXPECT_GT(worst_shortcut_error, 2e-6) << type_name(type);
  }
}

TEST(LevelSetDistance, FarPointsGetALowerBound) {
  const Tpms t(TpmsType::SchwarzP, 4.5e-3);
  const Vec3 centre = Vec3::Zero();  // f = −3 at the cell centre, far from f = 0
  const LevelSetDistance d = distance_to_level_set(t, 0.0, centre, 100e-6);
  EXPECT_FALSE(d.exact);
  EXPECT_LT(d.distance, -100e-6);
}
