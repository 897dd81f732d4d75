// Threads and restarts (issue 3 point 7, DESIGN "determinism"): the same scene gives the same
// bits with 1 and 2 threads and from run to run, for every compiled kernel, and a run
// restored from a checkpoint continues bit for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>

#include "common/error.hpp"
#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

// A frozen floor with an SDF plane under part of it and 800 mobile spheres (polydisperse,
// random velocities) raining onto it: contacts of every kind, cohesive and rolling if asked.
struct Scene {
  std::vector<ParticleInit> init;
  std::vector<std::shared_ptr<const WallField>> walls;
};

Scene rain(bool walls) {
  std::mt19937_64 rng(5);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };
  Scene s;
  int id = 1;
  const double d = 2 * kRadius;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j) s.init.push_back({id++, Vec3(i * d, j * d, 0.5 * d), kRadius, true});
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 8; ++k) {
        ParticleInit p{id++, Vec3((i + 0.3) * 1.05 * d, (j + 0.2) * 1.05 * d, (1.6 + k * 1.05) * d),
                       kRadius * (1 + 0.2 * u())};
        p.v = 0.2 * Vec3(u(), u(), u());
        s.init.push_back(p);
      }
  // 100 more resting on the SDF plane (at its static overlap under gravity), beside the
  // frozen floor, sliding in random directions.
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      ParticleInit p{id++, Vec3((i + 0.5) * 1.1 * d, (12 + j * 1.1) * d, kRadius - 6e-9), kRadius};
      p.v = Vec3(0.1 * u(), 0.1 * u(), 0);
      s.init.push_back(p);
    }
  if (walls) s.walls.push_back(sdf_plane(0.0, 2e-3, 10e-6, 60e-6));
  return s;
}

struct State {
  Snapshot snapshot;
  std::vector<Contact> contacts;
};

State run(const Scene& scene, SimulationConfig config, int threads, int steps) {
  config.threads = threads;
  Simulation sim(scene.init, config, scene.walls);
  sim.step(steps);
  return {sim.snapshot(), sim.contacts()};
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_identical(const State& a, const State& b, const std::string& what) {
  EXPECT_TRUE(same_bits(a.snapshot.id, b.snapshot.id)) << what;
  EXPECT_TRUE(same_bits(a.snapshot.x, b.snapshot.x)) << what;
  EXPECT_TRUE(same_bits(a.snapshot.v, b.snapshot.v)) << what;
  EXPECT_TRUE(same_bits(a.snapshot.omega, b.snapshot.omega)) << what;
  ASSERT_EQ(a.contacts.size(), b.contacts.size()) << what;
  for (std::size_t k = 0; k < a.contacts.size(); ++k) {
    EXPECT_EQ(a.contacts[k].id_i, b.contacts[k].id_i) << what;
    EXPECT_EQ(a.contacts[k].force, b.contacts[k].force) << what;
  }
}

struct Kernel {
  double kc, mu_r;
  bool walls;
};

class Determinism : public ::testing::TestWithParam<Kernel> {};

TEST_P(Determinism, OneAndTwoThreadsAndRepeatedRunsGiveTheSameBits) {
  const Kernel k = GetParam();
  const Scene scene = rain(k.walls);
  SimulationConfig config;
  config.material = paper_material(k.kc);
  config.material.rolling_friction = k.mu_r;
  const State one = run(scene, config, 1, 400);
  const State two = run(scene, config, 2, 400);
  const State again = run(scene, config, 2, 400);
  std::size_t wall_contacts = 0;
  for (const Contact& c : one.contacts) wall_contacts += c.id_j < 0;
  EXPECT_GT(one.contacts.size(), 50u);
  if (k.walls) {
    EXPECT_GT(wall_contacts, 50u);
  }
  expect_identical(one, two, "1 vs 2 threads");
  expect_identical(two, again, "run to run");
  // Frozen particles never move.
  for (std::size_t i = 0; i < two.snapshot.id.size(); ++i) {
    if (two.snapshot.frozen[i]) EXPECT_EQ(two.snapshot.v[i], Vec3::Zero());
  }
}

std::string kernel_name(const ::testing::TestParamInfo<Kernel>& info) {
  return std::string(info.param.kc > 0 ? "Sjkr" : "NoCohesion") + (info.param.mu_r > 0 ? "Cdt" : "NoRolling") +
         (info.param.walls ? "SdfWall" : "ParticlesOnly");
}

INSTANTIATE_TEST_SUITE_P(EveryKernel, Determinism,
                         ::testing::Values(Kernel{0, 0, false}, Kernel{35e3, 0, false}, Kernel{0, 0.1, false},
                                           Kernel{35e3, 0.1, false}, Kernel{0, 0, true}, Kernel{35e3, 0, true},
                                           Kernel{0, 0.1, true}, Kernel{35e3, 0.1, true}),
                         kernel_name);

TEST(Checkpoint, ARestoredRunContinuesBitForBit) {
  const Scene scene = rain(true);
  SimulationConfig config;
  config.material = paper_material(35e3);
  config.material.rolling_friction = 0.1;
  config.removal_box = RemovalBox{Vec3(0.5 * kRadius, -1, -1), Vec3(1, 1, 1)};  // some leave
  config.reorder_every = 3;  // storage re-sorts often, so the restart must carry that too
  config.threads = 2;
  const auto path = scratch_dir("checkpoint") / "run.ckpt";

  Simulation straight(scene.init, config, scene.walls);
  straight.step(600);

  Simulation first(scene.init, config, scene.walls);
  first.step(300);
  first.save_checkpoint(path);
  Simulation second = Simulation::restore(path, scene.walls, 1);
  second.step(300);

  EXPECT_EQ(second.step_count(), 600);
  EXPECT_GT(straight.removed_count(), 0);
  EXPECT_EQ(second.removed_count(), straight.removed_count());
  EXPECT_EQ(second.neighbor_rebuilds(), straight.neighbor_rebuilds());
  expect_identical({straight.snapshot(), straight.contacts()}, {second.snapshot(), second.contacts()},
                   "restart");
}

TEST(Checkpoint, ARestartWithOtherWallsOrAForeignFileIsRefused) {
  const Scene scene = rain(true);
  const auto dir = scratch_dir("checkpoint_bad");
  Simulation sim(scene.init, SimulationConfig{}, scene.walls);
  sim.save_checkpoint(dir / "a.ckpt");
  EXPECT_THROW(Simulation::restore(dir / "a.ckpt", {}), Error);
  EXPECT_THROW(Simulation::restore(dir / "a.ckpt", {sdf_plane(1e-6, 2e-3, 10e-6, 60e-6)}), Error);
  std::ofstream(dir / "junk.ckpt") << "not a checkpoint";
  EXPECT_THROW(Simulation::restore(dir / "junk.ckpt", scene.walls), Error);
}

}  // namespace
}  // namespace tpms::dem::test
