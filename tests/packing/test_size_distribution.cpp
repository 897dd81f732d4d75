// A size distribution (PHYSICS.md §5.1): the log-normal fit gives back the quantiles it was
// fitted to, the number distribution is the volume one weighted by d⁻³ (Hatch–Choate), a
// table's sizes are drawn in proportion to f/d³, the draws follow the distribution
// (Kolmogorov–Smirnov), and bad distributions are refused naming the value. A bed packed with
// a distribution reaches φ with shallow overlaps between spheres of any sizes, its spheres
// follow the distribution, and it is the same bed for any thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "config/size_distribution.hpp"
#include "packing/random_bed.hpp"

namespace tpms::packing {
using config::SizeDistribution;
using config::volume_quantile;
namespace {

constexpr double kUm = 1e-6;

// The Kolmogorov–Smirnov distance between the empirical CDF of `values` and `cdf`, counting
// ties (a table's sizes) on both sides of each jump.
template <class Cdf>
double ks_distance(std::vector<double> values, Cdf cdf) {
  std::sort(values.begin(), values.end());
  const double n = static_cast<double>(values.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < values.size();) {
    std::size_t end = k;
    while (end < values.size() && values[end] == values[k]) ++end;
    const double f = cdf(values[k]);
    worst = std::max({worst, std::abs(f - static_cast<double>(end) / n), std::abs(f - static_cast<double>(k) / n)});
    k = end;
  }
  return worst;
}

// The 1 % critical value of the KS distance for n draws (large n): 1.628 / √n.
double ks_critical(std::size_t n) { return 1.628 / std::sqrt(static_cast<double>(n)); }

void expect_error_naming(const std::function<void()>& f, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << "no error for " << what;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

TEST(SizeDistribution, TheLogNormalFitGivesBackItsQuantiles) {
  // Log-symmetric quantiles lie on the fit exactly; truncated far out, the CDF is the fit's.
  const double d10 = 20 * kUm, d90 = 45 * kUm, d50 = std::sqrt(d10 * d90);
  const SizeDistribution s = SizeDistribution::log_normal(d10, d50, d90, 1 * kUm, 1000 * kUm);
  EXPECT_NEAR(s.volume_cdf(d10), 0.10, 1e-9);
  EXPECT_NEAR(s.volume_cdf(d50), 0.50, 1e-9);
  EXPECT_NEAR(s.volume_cdf(d90), 0.90, 1e-9);
  EXPECT_NEAR(s.reference_diameter(), d50, 1e-9 * d50);
  // By number the median is exp(μ − 3σ²) (Hatch–Choate), smaller than by volume.
  EXPECT_NEAR(s.number_cdf(std::exp(s.mu() - 3 * s.sigma() * s.sigma())), 0.50, 1e-9);
  // The default truncation: D1 and D99 of the fit.
  const SizeDistribution t = SizeDistribution::log_normal(d10, d50, d90);
  EXPECT_NEAR(std::log(t.d_min()), s.mu() - 2.3263478740408408 * s.sigma(), 1e-12);
  EXPECT_NEAR(std::log(t.d_max()), s.mu() + 2.3263478740408408 * s.sigma(), 1e-12);
  // Asymmetric quantiles (a 15-45 um datasheet's 20/30/44): the least-squares line through
  // (−1.2816, ln 20), (0, ln 30), (1.2816, ln 44) has intercept the mean of the logs and slope
  // ln(44/20)/2.5631.
  const SizeDistribution a = SizeDistribution::log_normal(20 * kUm, 30 * kUm, 44 * kUm);
  EXPECT_NEAR(std::exp(a.mu()), std::cbrt(20.0 * 30.0 * 44.0) * kUm, 1e-18);
  EXPECT_NEAR(a.sigma(), std::log(2.2) / 2.5631031310892007, 1e-15);
}

TEST(SizeDistribution, TheNumberDistributionIsTheVolumeOneOverDiameterCubed) {
  // number_cdf against a direct sum of f_V(d) / d³ over fine steps of ln d.
  const SizeDistribution s = SizeDistribution::log_normal(20 * kUm, 30 * kUm, 44 * kUm, 15 * kUm, 60 * kUm);
  const int n = 20000;
  const double lo = std::log(s.d_min()), hi = std::log(s.d_max()), h = (hi - lo) / n;
  std::vector<double> cumulative(n + 1, 0.0);
  for (int k = 0; k < n; ++k) {
    const double x0 = lo + k * h;
    const double volume = s.volume_cdf(std::exp(x0 + h)) - s.volume_cdf(std::exp(x0));
    cumulative[k + 1] = cumulative[k] + volume * std::exp(-3 * (x0 + 0.5 * h));
  }
  for (const int k : {2000, 5000, 10000, 15000}) {
    const double d = std::exp(lo + k * h);
    EXPECT_NEAR(s.number_cdf(d), cumulative[k] / cumulative[n], 1e-6) << d;
  }
  // Spheres per solid volume: E_V[6 / (π d³)], the same sum.
  EXPECT_NEAR(s.spheres_per_volume() / (6 / std::numbers::pi * cumulative[n]), 1.0, 1e-6);
}

TEST(SizeDistribution, ATableIsDrawnInProportionToVolumeFractionOverDiameterCubed) {
  const SizeDistribution s = SizeDistribution::table({15 * kUm, 30 * kUm, 45 * kUm}, {0.2, 0.5, 0.3});
  const double w[3] = {0.2 / std::pow(15.0, 3), 0.5 / std::pow(30.0, 3), 0.3 / std::pow(45.0, 3)};
  const double total = w[0] + w[1] + w[2];
  EXPECT_NEAR(s.number_cdf(15 * kUm), w[0] / total, 1e-12);
  EXPECT_NEAR(s.number_cdf(30 * kUm), (w[0] + w[1]) / total, 1e-12);
  EXPECT_EQ(s.number_cdf(45 * kUm), 1.0);
  EXPECT_EQ(s.reference_diameter(), 30 * kUm);  // the size where the volume reaches a half
  int counts[3] = {0, 0, 0};
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const double d = s.draw(11, i);
    counts[d == 15 * kUm ? 0 : d == 30 * kUm ? 1 : 2]++;
  }
  for (int k = 0; k < 3; ++k) {
    const double p = w[k] / total, sd = std::sqrt(n * p * (1 - p));
    EXPECT_NEAR(counts[k], n * p, 4 * sd) << "size " << k;  // 4 σ of the binomial count
  }
}

TEST(SizeDistribution, DrawsFollowTheNumberDistribution) {
  const SizeDistribution s = SizeDistribution::log_normal(20 * kUm, 30 * kUm, 44 * kUm, 15 * kUm, 45 * kUm);
  std::vector<double> d;
  for (int i = 0; i < 20000; ++i) d.push_back(s.draw(3, 3 * i + 2));
  const double ks = ks_distance(d, [&](double x) { return s.number_cdf(x); });
  std::printf("KS distance of 20000 draws: %.4f (1 %% critical value %.4f)\n", ks, ks_critical(d.size()));
  EXPECT_LT(ks, ks_critical(d.size()));
  for (double x : d) {
    EXPECT_GE(x, s.d_min());
    EXPECT_LE(x, s.d_max());
  }
  // The same draw for the same (seed, index), another for another seed.
  EXPECT_EQ(s.draw(3, 2), d[0]);
  EXPECT_NE(s.draw(4, 2), d[0]);
}

TEST(SizeDistribution, BadDistributionsAreRefusedNamingTheValue) {
  expect_error_naming([] { SizeDistribution::log_normal(40 * kUm, 30 * kUm, 50 * kUm); }, "bed.d10 = 40 um");
  expect_error_naming([] { SizeDistribution::log_normal(20 * kUm, 30 * kUm, 25 * kUm); }, "bed.d90 = 25 um");
  expect_error_naming([] { SizeDistribution::log_normal(-20 * kUm, 30 * kUm, 45 * kUm); }, "bed.d10 = -20 um");
  expect_error_naming([] { SizeDistribution::log_normal(20 * kUm, 30 * kUm, 45 * kUm, 35 * kUm); },
                      "bed.d_min = 35 um");
  expect_error_naming([] { SizeDistribution::log_normal(20 * kUm, 30 * kUm, 45 * kUm, std::nullopt, -1 * kUm); },
                      "bed.d_max = -1 um");
  expect_error_naming([] { SizeDistribution::log_normal(20 * kUm, 30 * kUm, 45 * kUm, 0.0); }, "bed.d_min = 0 um");
  expect_error_naming([] { SizeDistribution::table({15 * kUm, -30 * kUm}, {0.5, 0.5}); }, "bed.sizes[1] = -30 um");
  expect_error_naming([] { SizeDistribution::table({30 * kUm, 15 * kUm}, {0.5, 0.5}); }, "bed.sizes[1] = 15 um");
  expect_error_naming([] { SizeDistribution::table({15 * kUm, 30 * kUm}, {0.5, 0.6}); }, "bed.fractions sum to 1.1");
  expect_error_naming(
      [] {
        SizeDistribution::table({15 * kUm, 30 * kUm}, {1.0});
      },
      "bed.fractions has 1 values for 2 sizes");
  expect_error_naming([] { SizeDistribution::table({15 * kUm, 30 * kUm}, {-0.5, 1.5}); }, "bed.fractions[0] = -0.5");
  expect_error_naming([] { SizeDistribution::table({}, {}); }, "bed.sizes is empty");
}

// A 15-45 µm powder (a 316L datasheet's kind) in a periodic cube 10 d_p wide.
BedOptions powder_cube(std::uint64_t seed) {
  BedOptions o;
  o.sizes = SizeDistribution::log_normal(20 * kUm, 30 * kUm, 44 * kUm, 15 * kUm, 45 * kUm);
  o.diameter = o.sizes->reference_diameter();
  const double a = 5 * 45 * kUm;
  o.box = {Vec3::Constant(-a), Vec3::Constant(a)};
  o.seed = seed;
  return o;
}

TEST(RandomBed, ASizeDistributionReachesThePackingFractionAndFollowsTheDistribution) {
  const BedOptions o = powder_cube(5);
  const Bed bed = pack_random_bed(o);
  ASSERT_EQ(bed.diameters.size(), bed.centres.size());
  double volume = 0.0;
  for (double d : bed.diameters) volume += std::numbers::pi / 6.0 * d * d * d;
  const double phi = volume / o.box.volume();
  std::printf("N = %zu, phi = %.5f, deepest overlap %.4f %% of the smaller diameter, %d steps\n", bed.centres.size(),
              phi, 100 * bed.stats.deepest_overlap, bed.stats.iterations);
  EXPECT_NEAR(phi, 0.62, 0.001);  // one largest sphere is 0.0005 of this box
  EXPECT_NEAR(bed.stats.packing_fraction, phi, 1e-9);
  EXPECT_EQ(bed.largest_diameter, 45 * kUm);
  // Overlaps, by brute force with the periodic minimum image, as a fraction of the smaller sphere.
  const Vec3 size = o.box.size();
  double deepest = 0.0;
  for (std::size_t i = 0; i < bed.centres.size(); ++i)
    for (std::size_t j = i + 1; j < bed.centres.size(); ++j) {
      Vec3 d = bed.centres[i] - bed.centres[j];
      for (int k = 0; k < 3; ++k) d[k] -= size[k] * std::round(d[k] / size[k]);
      const double contact = 0.5 * (bed.diameters[i] + bed.diameters[j]);
      deepest = std::max(deepest, (contact - d.norm()) / std::min(bed.diameters[i], bed.diameters[j]));
    }
  EXPECT_LT(deepest, o.max_overlap);
  EXPECT_NEAR(deepest, bed.stats.deepest_overlap, 1e-12);
  // The packed spheres are the distribution's: by number (KS at 1 %) and, their volume, by volume.
  const double ks = ks_distance(bed.diameters, [&](double x) { return o.sizes->number_cdf(x); });
  std::printf("KS distance of the bed's %zu diameters: %.4f (1 %% critical value %.4f)\n", bed.diameters.size(), ks,
              ks_critical(bed.diameters.size()));
  EXPECT_LT(ks, ks_critical(bed.diameters.size()));
  std::vector<double> by_size = bed.diameters;
  std::sort(by_size.begin(), by_size.end());
  double below = 0.0;
  std::size_t k = 0;
  for (; k < by_size.size() && below < 0.5 * volume; ++k) below += std::numbers::pi / 6.0 * std::pow(by_size[k], 3);
  EXPECT_NEAR(by_size[k - 1], o.diameter, 0.03 * o.diameter) << "the bed's volume median";
}

TEST(RandomBed, ATableOfOneSizeIsTheBedOfThatDiameter) {
  BedOptions one = powder_cube(4), table = powder_cube(4);
  one.sizes.reset();
  one.diameter = 30 * kUm;
  table.sizes = SizeDistribution::table({15 * kUm, 30 * kUm}, {0.0, 1.0});
  table.diameter = table.sizes->reference_diameter();
  const Bed a = pack_random_bed(one), b = pack_random_bed(table);
  EXPECT_EQ(a.centres, b.centres);
  EXPECT_EQ(a.diameters, b.diameters);
}

TEST(RandomBed, ASizeDistributionGivesTheSameBedForAnyThreadCount) {
  const BedOptions o = powder_cube(9);
  omp_set_num_threads(1);
  const Bed one = pack_random_bed(o);
  omp_set_num_threads(2);
  const Bed two = pack_random_bed(o);
  ASSERT_EQ(one.centres.size(), two.centres.size());
  for (std::size_t i = 0; i < one.centres.size(); ++i) {
    ASSERT_EQ(one.centres[i], two.centres[i]) << i;
    ASSERT_EQ(one.diameters[i], two.diameters[i]) << i;
  }
}

}  // namespace
}  // namespace tpms::packing
