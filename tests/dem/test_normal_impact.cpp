// Normal impact: two spheres, a sphere on a frozen particle, a sphere on an
// SDF plane, at 0.01, 0.1 and 1 m/s with the paper's material and Δt. Restitution against
// PHYSICS.md §2's e = 0.64 (1 %), contact duration against the PHYSICS.md §2 Hertz law (2 %).
#include <gtest/gtest.h>

#include <cmath>

#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

enum class Partner { Sphere, Frozen, SdfPlane };

struct Impact {
  double restitution;
  double duration;
  double reff, meff;
};

Impact collide(Partner partner, double v0, const Material& material, double dt) {
  const double r = kRadius;
  SimulationConfig config;
  config.material = material;
  config.time_step = dt;
  config.gravity = Vec3::Zero();
  const double gap = 2.37 * v0 * dt;  // contact starts between two steps
  std::vector<ParticleInit> init;
  std::vector<std::shared_ptr<const WallField>> walls;
  if (partner == Partner::SdfPlane) {
    walls.push_back(sdf_plane(0.0, 200e-6, 5e-6, 60e-6));
    init.push_back({1, Vec3(0, 0, r + gap), r, false, Vec3(0, 0, -v0)});
  } else if (partner == Partner::Frozen) {
    init.push_back({1, Vec3(0, 0, 2 * r + gap), r, false, Vec3(0, 0, -v0)});
    init.push_back({2, Vec3(0, 0, 0), r, true});
  } else {
    init.push_back({1, Vec3(0, 0, 2 * r + gap), r, false, Vec3(0, 0, -0.5 * v0)});
    init.push_back({2, Vec3(0, 0, 0), r, false, Vec3(0, 0, 0.5 * v0)});
  }
  Simulation sim(init, config, walls);
  auto state = [&](double& overlap, double& approach) {
    const Snapshot s = sim.snapshot();
    int a = s.id[0] == 1 ? 0 : 1;
    if (partner == Partner::SdfPlane) {
      overlap = r - s.x[a].z();
      approach = -s.v[a].z();
    } else {
      const int b = 1 - a;
      overlap = 2 * r - (s.x[a] - s.x[b]).norm();
      approach = s.v[b].z() - s.v[a].z();
    }
  };
  double overlap = 0, approach = 0, previous = 0, t_start = -1, t_end = -1;
  state(previous, approach);
  for (int k = 1; k < 100000 && t_end < 0; ++k) {
    sim.step(1);
    state(overlap, approach);
    if (previous <= 0 && overlap > 0) t_start = (k - 1 + previous / (previous - overlap)) * dt;
    if (previous > 0 && overlap <= 0) t_end = (k - 1 + previous / (previous - overlap)) * dt;
    previous = overlap;
  }
  sim.step(2);  // free flight now: the velocity is the rebound velocity
  state(overlap, approach);
  const double m = sphere_mass(r);
  const double reff = partner == Partner::SdfPlane ? r : r / 2;
  const double meff = partner == Partner::Sphere ? m / 2 : m;
  return {-approach / v0, t_end - t_start, reff, meff};
}

struct Case {
  Partner partner;
  double v0;
};

class NormalImpact : public ::testing::TestWithParam<Case> {};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  static const char* names[] = {"Sphere", "Frozen", "SdfPlane"};
  const int cm_per_s = static_cast<int>(std::lround(info.param.v0 * 100));
  return std::string(names[static_cast<int>(info.param.partner)]) + "_" + std::to_string(cm_per_s) + "cm_per_s";
}

TEST_P(NormalImpact, RestitutionAndContactDurationMatchTheHertzLawAtThePapersTimeStep) {
  const Case c = GetParam();
  const Material material = paper_material();
  const Impact got = collide(c.partner, c.v0, material, 1e-6);
  const ImpactTheory theory = normal_impact_theory(material, got.reff, got.meff, c.v0);
  RecordProperty("restitution", std::to_string(got.restitution));
  RecordProperty("duration_us", std::to_string(got.duration * 1e6));
  std::printf("impact v0 = %g m/s: e = %.5f (error %+.3f %%), duration %.4f us vs %.4f us (%+.3f %%)\n", c.v0,
              got.restitution, 100 * (got.restitution / 0.64 - 1), got.duration * 1e6, theory.duration * 1e6,
              100 * (got.duration / theory.duration - 1));
  EXPECT_NEAR(theory.restitution, 0.64, 1e-4);  // the damping law is built to give e exactly
  EXPECT_NEAR(got.restitution, 0.64, 0.01 * 0.64);
  EXPECT_NEAR(got.duration, theory.duration, 0.02 * theory.duration);
}

INSTANTIATE_TEST_SUITE_P(PaperMaterial, NormalImpact,
                         ::testing::Values(Case{Partner::Sphere, 0.01}, Case{Partner::Sphere, 0.1},
                                           Case{Partner::Sphere, 1.0}, Case{Partner::Frozen, 0.01},
                                           Case{Partner::Frozen, 0.1}, Case{Partner::Frozen, 1.0},
                                           Case{Partner::SdfPlane, 0.01}, Case{Partner::SdfPlane, 0.1},
                                           Case{Partner::SdfPlane, 1.0}),
                         case_name);

// Without damping (e = 1) the duration is Hertz's closed form and no energy is lost.
TEST(NormalImpact, UndampedContactTimeIsHertzsClosedForm) {
  Material material = paper_material();
  material.restitution = 1.0;
  for (double v0 : {0.01, 0.1, 1.0}) {
    const Impact got = collide(Partner::Frozen, v0, material, 1e-6);
    const double hertz = hertz_contact_time(material, got.reff, got.meff, v0);
    std::printf("undamped v0 = %g m/s: e = %.6f, duration %.4f us vs Hertz %.4f us (%+.3f %%)\n", v0, got.restitution,
                got.duration * 1e6, hertz * 1e6, 100 * (got.duration / hertz - 1));
    EXPECT_NEAR(got.restitution, 1.0, 0.005);
    EXPECT_NEAR(got.duration, hertz, 0.02 * hertz);
  }
}

}  // namespace
}  // namespace tpms::dem::test
