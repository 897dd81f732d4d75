// Walls: the SDF wall is the grid's distance plus a constant offset (PHYSICS.md
// §5.4), matches an analytic plane, and a particle can rest against an SDF wall and a frozen
// particle at once.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/plane_wall.hpp"
#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

// A sphere released just above the floor, after 20 ms: at rest on it.
Snapshot settle(const std::vector<ParticleInit>& init, std::shared_ptr<const WallField> floor) {
  SimulationConfig config;
  config.threads = 1;
  Simulation sim(init, config, {std::move(floor)});
  sim.step(20000);
  return sim.snapshot();
}

// Hertz under the weight alone: m g = 4/3 E* √R δ^{3/2} against a wall (R* = R).
double resting_overlap() {
  const double w = sphere_mass(kRadius) * 9.81;
  return std::pow(w / (4.0 / 3.0 * effective_modulus(paper_material()) * std::sqrt(kRadius)), 2.0 / 3.0);
}

TEST(Walls, SdfWallRestsASphereWhereHertzBalancesItsWeight) {
  for (double offset : {0.0, kRadius}) {
    // φ = φ_grid + offset: the wall the sphere sees stands `offset` below the grid's plane.
    const Snapshot s =
        settle({{1, Vec3(0, 0, kRadius - offset + 0.1e-6), kRadius}}, sdf_plane(0.0, 400e-6, 5e-6, 60e-6, offset));
    const double expected = -offset + kRadius - resting_overlap();
    std::printf("offset %.1f um: rests at z = %.9e m, expected %.9e m (overlap %.3e m)\n", offset * 1e6, s.x[0].z(),
                expected, resting_overlap());
    // The grid stores float distances: ~1e-12 m each at 20 µm from the surface, so 2e-11 m
    // (0.3 % of the resting overlap) bounds what interpolating them can give.
    EXPECT_NEAR(s.x[0].z(), expected, 2e-11);
    EXPECT_LT(s.v[0].norm(), 1e-9);
  }
}

TEST(Walls, SdfPlaneAndAnalyticPlaneGiveTheSameTrajectory) {
  // An oblique, spinning impact with cohesion: normal, tangential, cohesive and rolling terms
  // all act through the wall path. The SDF grid stores float distances, so agreement is to
  // float round-off of the distance (~1e-12 m), not to the bit.
  SimulationConfig config;
  config.material = paper_material(35e3);
  config.material.rolling_friction = 0.1;
  config.threads = 1;
  const std::vector<ParticleInit> init = {
      {1, Vec3(0, 0, kRadius + 0.3e-6), kRadius, false, Vec3(0.03, -0.01, -0.05), Vec3(500, 200, 0)}};
  Simulation sdf(init, config, {sdf_plane(0.0, 400e-6, 5e-6, 60e-6)});
  Simulation plane(init, config, {std::make_shared<PlaneWall>(Vec3::Zero(), Vec3(0, 0, 1))});
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    sdf.step(100);
    plane.step(100);
    worst = std::max(worst, (sdf.snapshot().x[0] - plane.snapshot().x[0]).norm());
  }
  std::printf("largest |x_sdf - x_plane| over 5 ms: %.2e m\n", worst);
  EXPECT_LT(worst, 1e-10);
  EXPECT_FALSE(sdf.contacts().empty()) << "cohesion should hold the sphere on the wall";
}

TEST(Walls, ASphereRestsAgainstAnSdfWallAndAFrozenParticleAtOnce) {
  // A sphere on the floor pressed sideways (gravity tilted 20°) against a frozen sphere lying
  // on the same floor: at rest, both contacts carry load and balance its weight.
  SimulationConfig config;
  config.gravity = 9.81 * Vec3(-std::sin(0.35), 0, -std::cos(0.35));
  config.threads = 1;
  const std::vector<ParticleInit> init = {{1, Vec3(2 * kRadius + 0.05e-6, 0, kRadius), kRadius},
                                          {2, Vec3(0, 0, kRadius), kRadius, true}};
  Simulation sim(init, config, {sdf_plane(0.0, 400e-6, 5e-6, 60e-6)});
  sim.step(30000);
  const auto contacts = sim.contacts();
  ASSERT_EQ(contacts.size(), 2u);
  Vec3 total = Vec3::Zero();
  bool wall = false, frozen = false;
  for (const Contact& c : contacts) {
    total += c.force;
    wall |= c.id_j == -1;
    frozen |= c.partner_frozen;
    EXPECT_GT(c.normal_force, 0.0);
  }
  EXPECT_TRUE(wall && frozen);
  const Vec3 weight = sphere_mass(kRadius) * config.gravity;
  std::printf("contact forces sum to (%.4e, %.4e, %.4e) N against the weight (%.4e, %.4e, %.4e) N\n", total.x(),
              total.y(), total.z(), weight.x(), weight.y(), weight.z());
  EXPECT_LT((total + weight).norm(), 1e-6 * weight.norm());
}

}  // namespace
}  // namespace tpms::dem::test
