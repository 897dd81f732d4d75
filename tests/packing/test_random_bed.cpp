// The random bed (PHYSICS.md §5.1): φ = 0.62 reached with no overlap deeper than 0.5 % of d_p,
// periodic (no wall effect at the faces), reproducible from its seed for any thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "packing/random_bed.hpp"

namespace tpms::packing {
namespace {

constexpr double kD = 45e-6;

BedOptions cube(double edge_in_d, std::uint64_t seed = 1) {
  BedOptions o;
  const double a = 0.5 * edge_in_d * kD;
  o.box = {Vec3::Constant(-a), Vec3::Constant(a)};
  o.seed = seed;
  return o;
}

// The deepest overlap over all pairs, by brute force with the periodic minimum image.
double deepest_periodic_overlap(const Bed& bed, const surface::Box& box) {
  const Vec3 size = box.size();
  double deepest = 0.0;
  for (std::size_t i = 0; i < bed.centres.size(); ++i)
    for (std::size_t j = i + 1; j < bed.centres.size(); ++j) {
      Vec3 d = bed.centres[i] - bed.centres[j];
      for (int k = 0; k < 3; ++k) d[k] -= size[k] * std::round(d[k] / size[k]);
      deepest = std::max(deepest, (bed.diameter - d.norm()) / bed.diameter);
    }
  return deepest;
}

TEST(RandomBed, ReachesThePackingFractionWithShallowOverlaps) {
  const BedOptions o = cube(14);
  const Bed bed = pack_random_bed(o);
  const double phi = static_cast<double>(bed.centres.size()) * std::numbers::pi / 6.0 * kD * kD * kD / o.box.volume();
  std::printf("N = %zu, phi = %.4f, deepest overlap %.4f %% of d_p, coordination %.2f, %d steps\n", bed.centres.size(),
              phi, 100 * bed.stats.deepest_overlap, bed.stats.mean_coordination, bed.stats.iterations);
  EXPECT_NEAR(phi, 0.62, 0.001);
  EXPECT_NEAR(bed.stats.packing_fraction, phi, 1e-12);
  // Checked independently of the relaxation's own neighbour list, across the periodic faces.
  const double deepest = deepest_periodic_overlap(bed, o.box);
  EXPECT_LT(deepest, 0.005);
  EXPECT_NEAR(deepest, bed.stats.deepest_overlap, 1e-12);
  for (const Vec3& x : bed.centres) EXPECT_TRUE(o.box.contains(x));
  // A dense random packing: most spheres touch several neighbours.
  EXPECT_GT(bed.stats.mean_coordination, 4.0);
  EXPECT_LT(bed.stats.mean_coordination, 8.0);
}

TEST(RandomBed, NoWallEffectAtTheFaces) {
  // Periodic while packing: the density next to a face equals the density inside.
  const BedOptions o = cube(20);
  const Bed bed = pack_random_bed(o);
  const double a = 0.5 * 20 * kD;
  std::size_t near_face = 0;
  for (const Vec3& x : bed.centres) near_face += (a - x.cwiseAbs().maxCoeff()) < kD;
  const double shell_fraction = 1.0 - std::pow((20.0 - 2.0) / 20.0, 3);
  const double expected = shell_fraction * static_cast<double>(bed.centres.size());
  std::printf("centres within d_p of a face: %zu, uniform density expects %.0f\n", near_face, expected);
  EXPECT_NEAR(static_cast<double>(near_face), expected, 0.05 * expected);
}

TEST(RandomBed, SameSeedSameBedAnyThreadCount) {
  const BedOptions o = cube(12, 7);
  omp_set_num_threads(1);
  const Bed one = pack_random_bed(o);
  omp_set_num_threads(2);
  const Bed two = pack_random_bed(o);
  ASSERT_EQ(one.centres.size(), two.centres.size());
  for (std::size_t i = 0; i < one.centres.size(); ++i) ASSERT_EQ(one.centres[i], two.centres[i]) << i;
  const Bed other = pack_random_bed(cube(12, 8));
  EXPECT_NE(one.centres[0], other.centres[0]);
}

TEST(RandomBed, RefusesImpossibleRequests) {
  BedOptions o = cube(12);
  o.packing_fraction = 0.7;
  EXPECT_THROW(pack_random_bed(o), Error);
  o = cube(2);
  EXPECT_THROW(pack_random_bed(o), Error);
}

}  // namespace
}  // namespace tpms::packing
