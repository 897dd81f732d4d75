// CDT rolling friction (LIGGGHTS rolling_model_cdt.h): a sphere rolling on a
// floor under a torque μ_r k_n δ R* decelerates at a = (5/7) μ_r g (I = 0.4 m R², no slip:
// m a = F_t and I a / R = −R F_t − μ_r m g R).
#include <gtest/gtest.h>

#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

double rolling_deceleration(bool frozen_floor, double mu_r) {
  const double v0 = 0.05;
  SimulationConfig config;
  config.material.rolling_friction = mu_r;
  std::vector<ParticleInit> init = {{1, Vec3(0, 0, kRadius), kRadius, false, Vec3(v0, 0, 0), Vec3(0, v0 / kRadius, 0)}};
  std::vector<std::shared_ptr<const WallField>> walls;
  if (frozen_floor) init.push_back({2, Vec3(0, 0, -10.0), 10.0, true});  // a 10 m frozen sphere: a flat floor here
  else walls.push_back(sdf_plane(0.0, 3e-3, 20e-6, 60e-6));
  Simulation sim(init, config, walls);
  EXPECT_EQ(sim.kernel_name().find("cdt") != std::string::npos, mu_r > 0) << sim.kernel_name();
  auto speed = [&] {
    const Particles& p = sim.particles();
    return p.v[p.id[0] == 1 ? 0 : 1].x();
  };
  sim.step(2000);
  const double v1 = speed();
  sim.step(8000);
  const double v2 = speed();
  return -(v2 - v1) / 8000e-6;
}

TEST(RollingFriction, CdtTorqueDeceleratesARollingSphereAtFiveSeventhsMuRG) {
  for (bool frozen : {false, true}) {
    for (double mu_r : {0.1, 0.3}) {
      const double a = rolling_deceleration(frozen, mu_r);
      const double expected = 5.0 / 7.0 * mu_r * 9.81;
      std::printf("%s, mu_r = %.1f: deceleration %.5f m/s2, (5/7) mu_r g = %.5f\n",
                  frozen ? "frozen sphere" : "SDF plane", mu_r, a, expected);
      EXPECT_NEAR(a, expected, 0.01 * expected);
    }
  }
}

TEST(RollingFriction, WithoutCdtARollingSphereKeepsItsSpeed) {
  const double a = rolling_deceleration(false, 0.0);
  EXPECT_LT(std::abs(a), 1e-3);
}

}  // namespace
}  // namespace tpms::dem::test
