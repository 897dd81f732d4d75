// The six TPMS fields of PHYSICS.md §4: zeros at points known in closed form, analytic gradients
// against finite differences, the period L, and the type names of the command line.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "common/error.hpp"
#include "surface/tpms.hpp"

using namespace tpms;
using namespace tpms::surface;

namespace {

constexpr double kL = 4.5e-3;  // 100 d_p
constexpr double kA = kL / 2;
const double kPi = std::numbers::pi;

// A point given in the paper's mapped coordinates x̄ = π(x − a)/a.
Vec3 from_mapped(double X, double Y, double Z) { return Vec3(kA + X * kA / kPi, kA + Y * kA / kPi, kA + Z * kA / kPi); }

}  // namespace

TEST(Tpms, VanishesOnPointsKnownInClosedForm) {
  // Each point is derived by hand from the formula; see the comment beside it.
  struct Case {
    TpmsType type;
    Vec3 x;
  };
  const double c_iwp = std::acos((4.0 - std::sqrt(24.0)) / 4.0);  // 4c − 2c² + 1 = 0
  const double c_frd = std::acos((4.0 - std::sqrt(32.0)) / 8.0);  // −4c² + 4c + 1 = 0
  const Case cases[] = {
      {TpmsType::SchwarzP, Vec3(kA / 2, kA / 2, kA / 2)},    // cos(−π/2)·3 = 0
      {TpmsType::SchwarzP, from_mapped(0.0, kPi, kPi / 2)},  // 1 − 1 + 0
      {TpmsType::Gyroid, Vec3(0, 0, 0)},                     // x̄ = −π: all sines 0
      {TpmsType::Gyroid, Vec3(kA, kA, kA)},                  // x̄ = 0: all sines 0
      {TpmsType::Diamond, from_mapped(kPi / 2, 0.0, 0.3)},   // cos x̄ = 0, sin ȳ = 0
      {TpmsType::IWP, from_mapped(0.0, 0.0, c_iwp)},
      {TpmsType::FRD, from_mapped(0.0, 0.0, c_frd)},
      {TpmsType::I2Y, from_mapped(0.0, 0.0, kPi / 3)},  // 1 + 2cos(2π/3) = 0
  };
  for (const Case& c : cases) {
    const Tpms t(c.type, kL);
    EXPECT_NEAR(t.value(c.x), 0.0, 1e-12) << type_name(c.type);
  }
}

TEST(Tpms, GradientEqualsFiniteDifference) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-kA, kA);
  for (TpmsType type : kAllTypes) {
    const Tpms t(type, kL);
    for (int i = 0; i < 200; ++i) {
      const Vec3 x(u(rng), u(rng), u(rng));
      Vec3 g;
      t.value_and_gradient(x, g);
      const double h = 1e-7 * kL;
      for (int k = 0; k < 3; ++k) {
        Vec3 e = Vec3::Zero();
        e[k] = h;
        const double fd = (t.value(x + e) - t.value(x - e)) / (2 * h);
        EXPECT_NEAR(g[k], fd, 1e-6 * t.lipschitz()) << type_name(type) << " axis " << k;
      }
      EXPECT_LE(g.norm(), t.lipschitz()) << type_name(type);
    }
  }
}

TEST(Tpms, IsPeriodicWithTheCellEdge) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-kA, kA);
  for (TpmsType type : kAllTypes) {
    const Tpms t(type, kL);
    for (int i = 0; i < 50; ++i) {
      const Vec3 x(u(rng), u(rng), u(rng));
      EXPECT_NEAR(t.value(x), t.value(x + Vec3(kL, -kL, 2 * kL)), 1e-9) << type_name(type);
    }
  }
}

TEST(TpmsType, NamesRoundTripAndAliasesAreAccepted) {
  for (TpmsType type : kAllTypes) EXPECT_EQ(parse_type(std::string(type_name(type))), type);
  EXPECT_EQ(parse_type("p"), TpmsType::SchwarzP);
  try {
    parse_type("octet");
    FAIL() << "octet accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("octet"), std::string::npos);
    EXPECT_NE(m.find("i2y"), std::string::npos);
  }
}
