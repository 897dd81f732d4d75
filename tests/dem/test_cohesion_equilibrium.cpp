// SJKR cohesion at rest (PHYSICS.md §2 check): two free spheres pulled together by
// k_c·A settle where the Hertz force balances it. Overlap and force within 0.5 % of the
// analytic balance; F/F_g ≈ 3.5, 28.1, 94.4, 222.9, 316.6 at 10, 20, 30, 40, 45 kJ/m³.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

// The contact force along the normal on particle 1 of a two-sphere simulation.
double normal_force(const Simulation& sim) {
  const auto contacts = sim.contacts();
  return contacts.empty() ? 0.0 : contacts[0].normal_force;
}

TEST(CohesiveEquilibrium, OverlapAndForceMatchTheHertzSjkrBalance) {
  const double r = kRadius;
  const double fg = sphere_mass(r) * 9.81;
  const struct {
    double kc, paper_ratio;  // PHYSICS.md §2's rounded F/F_g (0: not quoted there)
  } cases[] = {{10e3, 3.5}, {20e3, 28.1}, {25e3, 0}, {30e3, 94.4},  {35e3, 0},
               {37e3, 0},   {38e3, 0},    {39e3, 0}, {40e3, 222.9}, {45e3, 316.6}};
  std::printf("k_c (kJ/m3)  overlap/d engine  analytic  error     F/F_g engine  analytic  error\n");
  for (const auto& c : cases) {
    SimulationConfig config;
    config.material = paper_material(c.kc);
    config.gravity = Vec3::Zero();
    // Just touching at rest: cohesion pulls them in, the damped oscillation dies out.
    const std::vector<ParticleInit> init = {{1, Vec3(0, 0, 0), r}, {2, Vec3(0.3 * r, 0.2 * r, 0), r}};
    std::vector<ParticleInit> placed = init;
    const Vec3 axis = (init[1].x - init[0].x).normalized();
    placed[1].x = init[0].x + axis * (2 * r - 1e-3 * r);
    Simulation sim(placed, config);
    sim.step(20000);
    const Snapshot s = sim.snapshot();
    const double overlap = 2 * r - (s.x[0] - s.x[1]).norm();
    const double speed = std::max(s.v[0].norm(), s.v[1].norm());
    // The Hertz force at that overlap, from the engine's own normal slot: the same positions
    // with cohesion switched off and the spheres at rest.
    SimulationConfig no_cohesion = config;
    no_cohesion.material.cohesion_energy_density = 0.0;
    std::vector<ParticleInit> frozen_state = {{s.id[0], s.x[0], r}, {s.id[1], s.x[1], r}};
    const Simulation hertz_only(frozen_state, no_cohesion);
    const double hertz = normal_force(hertz_only);
    const double cohesive_total = normal_force(sim);

    const CohesiveEquilibrium theory = cohesive_equilibrium(config.material, r);
    std::printf("%8.0f     %.7f  %.7f  %+.1e   %9.4f  %9.4f  %+.1e\n", c.kc / 1e3, overlap / (2 * r),
                theory.overlap / (2 * r), overlap / theory.overlap - 1, hertz / fg, theory.force / fg,
                hertz / theory.force - 1);
    EXPECT_LT(speed, 1e-9) << "k_c = " << c.kc << ": the pair has not come to rest";
    EXPECT_NEAR(cohesive_total, 0.0, 1e-6 * hertz) << "k_c = " << c.kc << ": Hertz and SJKR do not balance";
    EXPECT_NEAR(overlap, theory.overlap, 0.005 * theory.overlap) << "k_c = " << c.kc;
    EXPECT_NEAR(hertz, theory.force, 0.005 * theory.force) << "k_c = " << c.kc;
    if (c.paper_ratio > 0) {
      EXPECT_NEAR(theory.force / fg, c.paper_ratio, 0.06) << "k_c = " << c.kc;
    }
  }
}

}  // namespace
}  // namespace tpms::dem::test
