// Threads and restarts (docs/DESIGN.md "Determinism"): the same scene gives the same
// bits with 1, 2 and 3 threads and from run to run, for every compiled kernel, and a run
// restored from a checkpoint continues bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <random>

#include "common/error.hpp"
#include "dem/contact_law.hpp"
#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

struct State {
  Snapshot snapshot;
  std::vector<Contact> contacts;
};

State run(const FloorScene& scene, SimulationConfig config, int threads, int steps) {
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

TEST_P(Determinism, OneTwoAndThreeThreadsAndRepeatedRunsGiveTheSameBits) {
  const Kernel k = GetParam();
  const FloorScene scene = rain(k.walls);
  SimulationConfig config;
  config.material = paper_material(k.kc);
  config.material.rolling_friction = k.mu_r;
  const State one = run(scene, config, 1, 400);
  const State two = run(scene, config, 2, 400);
  const State again = run(scene, config, 2, 400);
  const State three = run(scene, config, 3, 400);  // an odd count: the storage's sides take 2 and 1
  std::size_t wall_contacts = 0;
  for (const Contact& c : one.contacts) wall_contacts += c.id_j < 0;
  EXPECT_GT(one.contacts.size(), 50u);
  if (k.walls) {
    EXPECT_GT(wall_contacts, 50u);
  }
  expect_identical(one, two, "1 vs 2 threads");
  expect_identical(two, again, "run to run");
  expect_identical(one, three, "1 vs 3 threads");
  // Frozen particles never move.
  for (std::size_t i = 0; i < two.snapshot.id.size(); ++i) {
    if (two.snapshot.frozen[i]) {
      EXPECT_EQ(two.snapshot.v[i], Vec3::Zero());
    }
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

// The kernels run the law on kLanes contacts at once (lanes.hpp); a lane must give the bits
// of the same contact computed alone, or results would depend on which contacts share a
// call and on the instruction set. Sticking and sliding contacts, every slot, both kinds.
template <class Law>
void expect_lanes_equal_scalar() {
  std::mt19937_64 rng(11);
  const ContactConstants c = ContactConstants::from(paper_material(35e3));
  auto bits = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (int round = 0; round < 50; ++round) {
    V3<double> delta[kLanes], vi[kLanes], vj[kLanes], wi[kLanes], wj[kLanes], shear[kLanes];
    double r[kLanes], ri[kLanes], rj[kLanes], reff[kLanes], sm[kLanes];
    V3<Lanes> D, VI, VJ, WI, WJ, SH;
    Lanes R, RI, RJ, RE, SM;
    for (int l = 0; l < kLanes; ++l) {
      const RandomContact k = random_contact(rng, l % 2);  // sliding and sticking
      delta[l] = k.delta, vi[l] = k.vi, vj[l] = k.vj, wi[l] = k.wi, wj[l] = k.wj, shear[l] = k.shear;
      r[l] = k.r, ri[l] = k.ri, rj[l] = k.rj, reff[l] = k.reff, sm[l] = k.sqrt_meff;
      for (auto [lanes, one] :
           {std::pair{&D, &delta[l]}, {&VI, &vi[l]}, {&VJ, &vj[l]}, {&WI, &wi[l]}, {&WJ, &wj[l]}, {&SH, &shear[l]}}) {
        lanes->x[l] = one->x, lanes->y[l] = one->y, lanes->z[l] = one->z;
      }
      R[l] = r[l], RI[l] = ri[l], RJ[l] = rj[l], RE[l] = reff[l], SM[l] = sm[l];
    }
    V3<Lanes> SW = SH;
    V3<double> shear_wall[kLanes];
    std::copy(shear, shear + kLanes, shear_wall);
    const ContactForce<Lanes> all = Law::sphere(c, 1e-6, true, D, R, (RI + RJ) - R, RI, RJ, RE, SM, VI, VJ, WI, WJ, SH);
    const ContactForce<Lanes> all_wall = Law::wall(c, 1e-6, true, D * (1.0 / R), RI - 1e-7, RI, SM, VI, WI, SW);
    for (int l = 0; l < kLanes; ++l) {
      const ContactForce<double> one = Law::sphere(c, 1e-6, true, delta[l], r[l], (ri[l] + rj[l]) - r[l], ri[l], rj[l],
                                                   reff[l], sm[l], vi[l], vj[l], wi[l], wj[l], shear[l]);
      const ContactForce<double> one_wall =
          Law::wall(c, 1e-6, true, delta[l] * (1.0 / r[l]), ri[l] - 1e-7, ri[l], sm[l], vi[l], wi[l], shear_wall[l]);
      const std::pair<const V3<Lanes>*, const V3<double>*> pairs[] = {
          {&all.force, &one.force}, {&all.torque_i, &one.torque_i},     {&all.torque_j, &one.torque_j},
          {&SH, &shear[l]},         {&all_wall.force, &one_wall.force}, {&all_wall.torque_i, &one_wall.torque_i},
          {&SW, &shear_wall[l]}};
      for (auto [lanes, one_value] : pairs)
        EXPECT_TRUE(bits(lanes->x[l], one_value->x) && bits(lanes->y[l], one_value->y) &&
                    bits(lanes->z[l], one_value->z))
            << "lane " << l << " round " << round;
    }
  }
}

TEST(Lanes, EveryLaneGivesTheBitsOfItsContactComputedAlone) {
  expect_lanes_equal_scalar<ContactLaw<NoCohesion, NoRolling>>();
  expect_lanes_equal_scalar<ContactLaw<SjkrCohesion, NoRolling>>();
  expect_lanes_equal_scalar<ContactLaw<NoCohesion, CdtRolling>>();
  expect_lanes_equal_scalar<ContactLaw<SjkrCohesion, CdtRolling>>();
  expect_lanes_equal_scalar<ContactLaw<SjkrNetCapCohesion, NoRolling>>();
  expect_lanes_equal_scalar<ContactLaw<SjkrNetCapCohesion, CdtRolling>>();
}

// A run of 600 steps against one saved at step 300 and restored on one thread.
void expect_restart_identical(const Vibration& vibration, const std::string& name, const Rotation& rotation = {},
                              Precision precision = Precision::Double) {
  const FloorScene scene = rain(true);
  SimulationConfig config;
  config.material = paper_material(35e3);
  config.material.rolling_friction = 0.1;
  config.removal_box = RemovalBox{Vec3(0.5 * kRadius, -1, -1), Vec3(1, 1, 1)};  // some leave
  config.reorder_every = 3;  // storage re-sorts often, so the restart must carry that too
  config.threads = 2;
  config.vibration = vibration;
  config.rotation = rotation;
  config.precision = precision;
  if (rotation.active())
    config.removal_box = RemovalBox{Vec3(0.5 * kRadius, -0.5e-3, -0.5e-3), Vec3(1.5e-3, 1.5e-3, 1.5e-3)};
  const auto path = scratch_dir(name) / "run.ckpt";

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
  EXPECT_EQ(second.kernel_name(), straight.kernel_name());
  expect_identical({straight.snapshot(), straight.contacts()}, {second.snapshot(), second.contacts()}, "restart");
}

TEST(Checkpoint, ARestoredRunContinuesBitForBit) { expect_restart_identical(Vibration{}, "checkpoint"); }

TEST(Checkpoint, ARestoredRunContinuesBitForBitInTheMiddleOfAVibrationSweep) {
  // Saved at 300 µs, in the second cycle of a 4 kHz → 5 kHz sweep of 50 g along [011].
  Vibration v;
  v.direction = Vec3(0, 1, 1).normalized();
  v.frequency = 4e3;
  v.sweep_to = 5e3;
  v.amplitude = 50 * 9.81 / std::pow(2 * std::numbers::pi * v.frequency, 2);
  v.start = 20e-6;
  v.stop = 500e-6;
  expect_restart_identical(v, "checkpoint_vibration");
}

TEST(Checkpoint, ARestoredRunContinuesBitForBitInTheMiddleOfATiltRampOfASpinningPart) {
  // Saved at 300 µs, halfway up a 2° tilt about [100] from 100 to 500 µs, in a part spinning
  // at 600 rpm about [011].
  Rotation r;
  r.centre = Vec3(0.5e-3, 0.5e-3, 0.3e-3);
  r.spin_axis = Vec3(0, 1, 1).normalized();
  r.spin_rate = 600.0 * 2.0 * std::numbers::pi / 60.0;
  r.tilt = {{100e-6, 0.0}, {500e-6, 2.0 * std::numbers::pi / 180.0}};
  expect_restart_identical(Vibration{}, "checkpoint_rotation", r);
}

// A mixed-precision run's checkpoint ends with its precision (one byte a double run's
// checkpoint does not have), so the run resumes mixed, bit for bit.
TEST(Checkpoint, AMixedPrecisionRunIsRestoredMixedAndContinuesBitForBit) {
  expect_restart_identical(Vibration{}, "checkpoint_mixed", {}, Precision::Mixed);
  const FloorScene scene = rain(true);
  const auto dir = scratch_dir("checkpoint_mixed_size");
  SimulationConfig mixed;
  mixed.precision = Precision::Mixed;
  Simulation(scene.init, SimulationConfig{}, scene.walls).save_checkpoint(dir / "double.ckpt");
  Simulation(scene.init, mixed, scene.walls).save_checkpoint(dir / "mixed.ckpt");
  EXPECT_EQ(std::filesystem::file_size(dir / "mixed.ckpt"), std::filesystem::file_size(dir / "double.ckpt") + 1);
  EXPECT_NE(Simulation::restore(dir / "mixed.ckpt", scene.walls).kernel_name().find("mixed"), std::string::npos);
  EXPECT_EQ(Simulation::restore(dir / "double.ckpt", scene.walls).kernel_name().find("mixed"), std::string::npos);
}

TEST(Checkpoint, ARestartWithOtherWallsOrAForeignFileIsRefused) {
  const FloorScene scene = rain(true);
  const auto dir = scratch_dir("checkpoint_bad");
  Simulation sim(scene.init, SimulationConfig{}, scene.walls);
  sim.save_checkpoint(dir / "a.ckpt");
  EXPECT_THROW(Simulation::restore(dir / "a.ckpt", {}), Error);
  EXPECT_THROW(Simulation::restore(dir / "a.ckpt", {sdf_plane(1e-6, 2e-3, 10e-6, 60e-6)}), Error);
  std::ofstream(dir / "junk.ckpt") << "not a checkpoint";
  EXPECT_THROW(Simulation::restore(dir / "junk.ckpt", scene.walls), Error);
  std::filesystem::copy_file(dir / "a.ckpt", dir / "tail.ckpt");
  std::ofstream(dir / "tail.ckpt", std::ios::app | std::ios::binary) << '\7';  // not a precision flag
  EXPECT_THROW(Simulation::restore(dir / "tail.ckpt", scene.walls), Error);
}

}  // namespace
}  // namespace tpms::dem::test
