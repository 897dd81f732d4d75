// Hard cases at a real TPMS wall: a cell packed and carved by the pipeline, its
// trapped spheres thrown at the shell. 10 m/s on a 4 d_p shell, frozen particles or SDF: no
// sphere ends on the far side (with the paper's scaled-down modulus the impacts overlap more
// than the guard allows, and the run stops saying so). 1 m/s on a 1 d_p shell: spheres get
// through, and the run reports it. A sphere on the SDF's zero level, at its band edge and at
// a clip edge of the cell: each runs, finite, on its side.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "common/error.hpp"
#include "common/splitmix.hpp"
#include "config/scene_config.hpp"
#include "dem/simulation.hpp"
#include "evacuation/evacuation_run.hpp"
#include "evacuation/evacuation_setup.hpp"
#include "evacuation/leakage.hpp"
#include "packing/scene.hpp"

namespace tpms::evacuation {
namespace {

constexpr double kD = 45e-6;

// A Gyroid cell of L = cells_dp d_p, shell thickness_dp d_p thick.
config::SceneConfig config_of(double cells_dp, double thickness_dp, const std::string& wall, double youngs_modulus,
                              double time_step) {
  std::ostringstream t;
  t << "[cell]\ntype = \"gyroid\"\nsize = \"" << cells_dp * 45 << "um\"\nthickness = \"" << thickness_dp * 45
    << "um\"\nshell = \"levelset\"\n"
    << "[bed]\ndiameter = \"45um\"\npacking_fraction = 0.62\nseed = 3\n"
    << "[material]\nyoungs_modulus = " << youngs_modulus
    << "\npoisson_ratio = 0.3\ndensity = 7980.0\nfriction = 0.5\nrolling_friction = 0.0\n"
       "restitution = 0.64\ncohesion_kJ_per_m3 = 0.0\n"
    << "[run]\ntime_step = " << time_step << "\nsteps = 1000\noutput_every = 100\nwall = \"" << wall << "\"\n";
  return config::parse_scene_config(t.str(), "hard case");
}

// The scene with every trapped sphere thrown in its own random direction at `speed`.
packing::Scene thrown(const config::SceneConfig& c, double speed) {
  packing::Scene s = packing::make_scene(c, "test");
  s.v.assign(s.x.size(), Vec3::Zero());
  s.omega.assign(s.x.size(), Vec3::Zero());
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (s.role[i] == packing::Role::Trapped)
      s.v[i] = speed * (unit_cube_point(11, i) - Vec3::Constant(0.5)).normalized();
  return s;
}

struct Outcome {
  std::size_t leaked = 0;
  std::string error;
};

Outcome run_steps(const packing::Scene& s, std::int64_t steps) {
  Outcome out;
  const EvacuationSetup setup = make_evacuation(s, 2);
  LeakWatch leaks(packing::stored_regions(s.config, s.c2, s.c3), s.config.kept_side);
  try {
    dem::Simulation sim(setup.particles, setup.config, setup.walls);
    for (std::int64_t k = 0; k < steps; k += 250) {
      sim.step(250);
      leaks.look(sim.snapshot());
    }
  } catch (const Error& e) {
    out.error = e.what();
  }
  out.leaked = leaks.ids().size();
  return out;
}

// 211 GPa, the real steel modulus (PHYSICS.md §1 scales it down 10⁵ times): a 10 m/s impact then
// overlaps by 1 % of d_p; Δt = 4 ns is 0.17 of its Rayleigh time. 5000 steps: 4.4 d_p of flight.
TEST(ShellHardCases, TenMetresPerSecondOnAFourDiameterShellLeavesNoSphereOnTheFarSide) {
  for (const std::string wall : {"particles", "sdf"}) {
    const packing::Scene s = thrown(config_of(24, 4, wall, 2.11e11, 4e-9), 10.0);
    const Outcome o = run_steps(s, 5000);
    std::printf("%s wall, 10 m/s, 211 GPa: %zu trapped spheres, %zu on the far side%s%s\n", wall.c_str(),
                s.counts.trapped, o.leaked, o.error.empty() ? "" : "; ", o.error.c_str());
    EXPECT_EQ(o.error, "") << wall;
    EXPECT_EQ(o.leaked, 0u) << wall;
  }
}

TEST(ShellHardCases, TenMetresPerSecondWithThePapersSoftModulusIsStoppedByTheOverlapGuard) {
  const packing::Scene s = thrown(config_of(24, 4, "particles", 2.11e6, 1e-6), 10.0);
  const Outcome o = run_steps(s, 1000);
  std::printf("%s\n", o.error.c_str());
  EXPECT_NE(o.error.find("overlap"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("the time step is too large for the impact speeds"), std::string::npos);
  EXPECT_EQ(o.leaked, 0u);
}

// The run itself reports leakage: a warning, leaked_ids.txt and summary.json.
TEST(ShellHardCases, OneMetrePerSecondOnAOneDiameterShellIsReportedAsLeakage) {
  const config::SceneConfig c = config_of(16, 1, "particles", 2.11e6, 1e-6);
  const packing::Scene s = thrown(c, 1.0);
  const auto dir = std::filesystem::temp_directory_path() / ("tpms_leak_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  run_evacuation(s, c, "hard case", dir, 2);
  std::ifstream summary(dir / "summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  const std::string json = text.str();
  const auto at = json.find("\"leaked_through_wall\": ");
  ASSERT_NE(at, std::string::npos) << json;
  const long leaked = std::stol(json.substr(at + 23));
  std::printf("1 d_p shell, 1 m/s: %ld of %zu trapped spheres passed through the wall\n", leaked, s.counts.trapped);
  EXPECT_GT(leaked, 0);
  std::ifstream ids(dir / "leaked_ids.txt");
  long lines = 0;
  for (std::string line; std::getline(ids, line);) ++lines;
  EXPECT_EQ(lines, leaked);
  std::filesystem::remove_all(dir);
}

// Points of the SDF wall at signed distance `target` from its zero level (the mesh, where a
// sphere centre touches), found by projecting trapped centres along the normal.
Vec3 project(dem::WallSampler& sampler, Vec3 x, double target) {
  for (int k = 0; k < 20; ++k) {
    const dem::WallSample w = sampler.sample(x);
    if (!w.resolved) return Vec3::Constant(std::nan(""));
    x -= (w.distance - target) * w.normal;
  }
  return x;
}

TEST(ShellHardCases, SpheresOnTheSdfZeroLevelAtItsBandEdgeAndAtAClipEdgeRunFinite) {
  config::SceneConfig c = config_of(24, 4, "sdf", 2.11e6, 1e-6);
  const packing::Scene s = packing::make_scene(c, "test");
  const auto walls = make_walls(c, s.c2, s.c3);
  const auto sampler = walls.front()->sampler();
  const double r = 0.5 * kD, reach = walls.front()->reach();
  const double lo = 0.0, hi = c.shell.cell_size;  // the cell [0, L]³
  // One sphere exactly on the zero level (touching, no overlap), one just inside the band's
  // edge moving at 0.5 m/s towards the wall, one on the zero level within d_p of a face of
  // the cell where the grid is clipped, moving out through it.
  std::vector<dem::ParticleInit> p;
  Vec3 edge_normal = Vec3::Zero();
  for (std::size_t i = 0; i < s.x.size() && p.size() < 3; ++i) {
    if (s.role[i] != packing::Role::Trapped) continue;
    const Vec3 x = s.x[i];
    const bool near_face = (x.array() - lo).minCoeff() < kD || (hi - x.array()).minCoeff() < kD;
    if (p.empty() && !near_face) {
      const Vec3 on = project(*sampler, x, r);
      if (on.allFinite()) p.push_back({1, on, r});
    } else if (p.size() == 1 && !near_face) {
      const Vec3 at = project(*sampler, x, reach - 0.1e-6);
      const dem::WallSample w = sampler->sample(at);
      if (at.allFinite() && w.resolved && (at - p[0].x).norm() > 4 * kD) {
        dem::ParticleInit q{2, at, r};
        q.v = -0.5 * w.normal;
        edge_normal = w.normal;
        p.push_back(q);
      }
    } else if (p.size() == 2 && near_face) {
      const Vec3 on = project(*sampler, x, r);
      const bool still_near = (on.array() - lo).minCoeff() < kD || (hi - on.array()).minCoeff() < kD;
      if (on.allFinite() && still_near && (on - p[0].x).norm() > 4 * kD && (on - p[1].x).norm() > 4 * kD) {
        dem::ParticleInit q{3, on, r};
        const Vec3 centre = Vec3::Constant(0.5 * (lo + hi));
        q.v = 0.2 * (on - centre).normalized();
        p.push_back(q);
      }
    }
  }
  ASSERT_EQ(p.size(), 3u);
  EvacuationSetup setup = make_evacuation(s, 1);
  dem::Simulation sim(p, setup.config, walls);
  double nearest = 1.0, away = 0.0;
  for (int k = 0; k < 2000; ++k) {
    sim.step(1);
    const dem::Particles& q = sim.particles();
    for (std::size_t i = 0; i < q.mobile_count(); ++i) {
      if (sim.is_removed(i)) continue;
      ASSERT_TRUE(q.x[i].allFinite() && q.v[i].allFinite()) << "id " << q.id[i] << " step " << k;
      if (q.id[i] == 2 && k < 400) {
        nearest = std::min(nearest, sampler->sample(q.x[i]).distance);
        away = q.v[i].dot(edge_normal);
      }
    }
  }
  const dem::Snapshot end = sim.snapshot();
  bool clip_sphere_left = true;
  for (std::int64_t id : end.id) clip_sphere_left &= id != 3;
  std::printf(
      "after 2000 steps: %zu of 3 spheres in the cell; the band-edge sphere came within %.3f d_p "
      "of the wall's zero level (touching: < %.3f) and left it at %.3f m/s (0.5 m/s in)\n",
      end.id.size(), nearest / kD, r / kD, away);
  EXPECT_LT(nearest, r);          // the sphere from the band's edge met the wall
  EXPECT_GT(nearest, 0.5 * r);    // without a deep overlap
  EXPECT_GT(away, 0.2);           // and bounced (e = 0.64 head on)
  EXPECT_TRUE(clip_sphere_left);  // the clip-edge sphere left through the face, removed
  LeakWatch leaks(packing::stored_regions(c, s.c2, s.c3), c.kept_side);
  leaks.look(sim.snapshot());
  EXPECT_EQ(leaks.ids().size(), 0u);
}

}  // namespace
}  // namespace tpms::evacuation
