// Only what the scene needs runs (issue 3 point 3): the scene's parameters pick one compiled
// kernel, once. The cost of each effect is measured in tools/bench/vs_liggghts.sh.
#include <gtest/gtest.h>

#include "dem/plane_wall.hpp"
#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

std::string kernel_for(double kc, double mu_r, bool walls) {
  SimulationConfig config;
  config.material = paper_material(kc);
  config.material.rolling_friction = mu_r;
  std::vector<std::shared_ptr<const WallField>> w;
  if (walls) w.push_back(std::make_shared<PlaneWall>(Vec3(0, 0, -1), Vec3(0, 0, 1)));
  const Simulation sim({{1, Vec3::Zero(), kRadius}}, config, w);
  return sim.kernel_name();
}

TEST(KernelSelection, TheScenesParametersPickOneOfTheEightKernels) {
  EXPECT_EQ(kernel_for(0, 0, false), "hertz/history (particles only)");
  EXPECT_EQ(kernel_for(35e3, 0, false), "hertz/history/sjkr (particles only)");
  EXPECT_EQ(kernel_for(0, 0.1, false), "hertz/history/cdt (particles only)");
  EXPECT_EQ(kernel_for(35e3, 0.1, false), "hertz/history/sjkr/cdt (particles only)");
  EXPECT_EQ(kernel_for(0, 0, true), "hertz/history + wall fields");
  EXPECT_EQ(kernel_for(35e3, 0, true), "hertz/history/sjkr + wall fields");
  EXPECT_EQ(kernel_for(0, 0.1, true), "hertz/history/cdt + wall fields");
  EXPECT_EQ(kernel_for(35e3, 0.1, true), "hertz/history/sjkr/cdt + wall fields");
}

}  // namespace
}  // namespace tpms::dem::test
