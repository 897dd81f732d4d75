// The mixed-precision pair kernel (`[run] precision = "mixed"`, docs/DESIGN.md "Precision"):
// every float lane against its contact computed in double, to the tolerance single precision
// reaches; a mixed run's bits do not depend on the thread count, it is named, and it stays
// near the double run; a checkpoint keeps the precision.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

constexpr double kD = 2 * kRadius;

// |a − b| / |b| for lane l of a and the double vector b (b ≠ 0).
double relative_error(const V3<FloatLanes>& a, int l, const V3<double>& b) {
  const V3<double> d{a.x[l] - b.x, a.y[l] - b.y, a.z[l] - b.z};
  return std::sqrt(squared_norm(d) / squared_norm(b));
}

// The relative errors of the force, both torques and the updated history over 200 × 16
// random contacts (random_contact, half of them sliding), sorted.
template <class Law>
std::vector<double> float_lane_errors() {
  std::mt19937_64 rng(17);
  const ContactConstants c = ContactConstants::from(paper_material(35e3));
  std::vector<double> errors;
  for (int round = 0; round < 200; ++round) {
    RandomContact k[kFloatLanes];
    V3<FloatLanes> D, VI, VJ, WI, WJ, SH;
    FloatLanes R, OV, RI, RJ, RE, SM;
    for (int l = 0; l < kFloatLanes; ++l) {
      k[l] = random_contact(rng, l % 2);  // sliding and sticking
      for (auto [lanes, one] : {std::pair{&D, &k[l].delta},
                                {&VI, &k[l].vi},
                                {&VJ, &k[l].vj},
                                {&WI, &k[l].wi},
                                {&WJ, &k[l].wj},
                                {&SH, &k[l].shear}}) {
        lanes->x[l] = one->x, lanes->y[l] = one->y, lanes->z[l] = one->z;
      }
      R[l] = k[l].r, OV[l] = k[l].overlap, RI[l] = k[l].ri, RJ[l] = k[l].rj, SM[l] = k[l].sqrt_meff;
    }
    RE = RI * RJ / (RI + RJ);  // as the kernel forms R*: in float
    const ContactForce<FloatLanes> all = Law::sphere(c, 1e-6, true, D, R, OV, RI, RJ, RE, SM, VI, VJ, WI, WJ, SH);
    for (int l = 0; l < kFloatLanes; ++l) {
      const ContactForce<double> one =
          Law::sphere(c, 1e-6, true, k[l].delta, k[l].r, k[l].overlap, k[l].ri, k[l].rj, k[l].reff, k[l].sqrt_meff,
                      k[l].vi, k[l].vj, k[l].wi, k[l].wj, k[l].shear);
      for (double e : {relative_error(all.force, l, one.force), relative_error(all.torque_i, l, one.torque_i),
                       relative_error(all.torque_j, l, one.torque_j), relative_error(SH, l, k[l].shear)})
        errors.push_back(e);
    }
  }
  std::sort(errors.begin(), errors.end());
  return errors;
}

// Float's unit round-off is 6e-8. Half the results lie within 5e-7 of double's and 99 % within
// 2e-5 (measured: printed). The few beyond are contacts where a result is a small difference
// of large terms: a tangential velocity of the contact point that the spins nearly cancel,
// or, with the net cap, a Hertz force that the SJKR pull nearly cancels; their error is
// float's round-off of the terms, not of the result.
TEST(Precision, HalfTheFloatLanesAreTheirContactInDoubleTo5e7And99PercentTo2e5) {
  const std::vector<double> errors[] = {float_lane_errors<ContactLaw<NoCohesion, NoRolling>>(),
                                        float_lane_errors<ContactLaw<SjkrCohesion, NoRolling>>(),
                                        float_lane_errors<ContactLaw<SjkrNetCapCohesion, NoRolling>>(),
                                        float_lane_errors<ContactLaw<SjkrCohesion, CdtRolling>>()};
  const char* names[] = {"hertz/history", "+sjkr", "+sjkr/net-cap", "+sjkr/cdt"};
  for (int k = 0; k < 4; ++k) {
    const std::vector<double>& e = errors[k];
    const double median = e[e.size() / 2], p99 = e[e.size() * 99 / 100];
    std::printf("%-14s float lane against double: median %.1e, 99th percentile %.1e, largest %.1e\n", names[k], median,
                p99, e.back());
    EXPECT_LT(median, 5e-7) << names[k];
    EXPECT_LT(p99, 2e-5) << names[k];
    EXPECT_GT(median, 0.0) << names[k] << ": the float lanes gave double's bits, so they are not float";
  }
}

// The rain of dem_test_support (its SDF plane included: walls stay double) for 400 steps in
// mixed precision, cohesive and rolling: the same bits on 1, 2 and 3 threads; the kernel says
// it is mixed; the positions within 1e-3 d_p of the double run's, which they do not equal.
TEST(Precision, AMixedRunIsThreadIndependentNamedAndNearTheDoubleRun) {
  const FloorScene scene = rain(true);
  SimulationConfig config;
  config.material = paper_material(35e3);
  config.material.rolling_friction = 0.1;
  auto run = [&](Precision precision, int threads) {
    SimulationConfig c = config;
    c.precision = precision;
    c.threads = threads;
    Simulation sim(scene.init, c, scene.walls);
    sim.step(400);
    return std::pair{sim.snapshot(), sim.kernel_name()};
  };
  const auto [one, name] = run(Precision::Mixed, 1);
  const auto [two, name2] = run(Precision::Mixed, 2);
  const auto [three, name3] = run(Precision::Mixed, 3);
  const auto [exact, exact_name] = run(Precision::Double, 2);
  EXPECT_NE(name.find(", mixed precision"), std::string::npos) << name;
  EXPECT_EQ(exact_name.find("mixed"), std::string::npos) << exact_name;
  EXPECT_TRUE(one.x == two.x && one.v == two.v && one.omega == two.omega) << "1 vs 2 threads";
  EXPECT_TRUE(one.x == three.x && one.v == three.v && one.omega == three.omega) << "1 vs 3 threads";
  ASSERT_EQ(one.id, exact.id);
  double worst = 0;
  for (std::size_t k = 0; k < one.x.size(); ++k) worst = std::max(worst, (one.x[k] - exact.x[k]).norm() / kD);
  std::printf("400 steps: largest |x_mixed - x_double| = %.2e d_p\n", worst);
  EXPECT_GT(worst, 0.0);
  EXPECT_LT(worst, 1e-3);  // measured 2.8e-4: forces 1e-7 to 1e-5 off, for 400 steps of collisions
}

}  // namespace
}  // namespace tpms::dem::test
