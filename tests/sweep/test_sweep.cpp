// The sweep's plan: types × sizes × k_c in order, sizes scaled to the same t*, the shell fitted
// where asked, and what an output directory already holds reused, resumed or refused by the
// rule the study scripts share (a finished or stopped run must have been made from the same
// scene with the same settings, run.checkpoint_every aside).
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "common/output_file.hpp"
#include "sweep/sweep.hpp"

namespace tpms::sweep {
namespace {

namespace fs = std::filesystem;

Request small_request(const fs::path& out) {
  Request r;
  r.base = config::read_scene_config(fs::path(TPMS_SOURCE_DIR) / "data/scenes/test_small.toml");
  r.types = {surface::TpmsType::SchwarzP, surface::TpmsType::Gyroid};
  r.sizes_dp = {12, 16};
  r.kcs = {0, 35};
  r.out = out;
  return r;
}

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("test_sweep_" + std::to_string(::getpid()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Scratch() { fs::remove_all(dir), fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
};

// A run directory as evacuate leaves it: config.toml naming its scene, and summary.json when done.
void fake_run(const Job& j, const config::SceneConfig& made, bool finished) {
  fs::create_directories(j.run);
  write_text_atomically(fs::path(j.run) / "config.toml", "# scene: " + j.scene + "\n" + config::to_toml(made));
  write_text_atomically(fs::path(j.run) / (finished ? "summary.json" : "checkpoint.bin"), "{}");
}

TEST(SweepPlan, TypesSizesAndKcInOrderEachSizeToTheSameTime) {
  Scratch s;
  const Plan p = plan(small_request(s.dir));
  ASSERT_EQ(p.jobs.size(), 8u);
  ASSERT_EQ(p.to_pack.size(), 4u);
  EXPECT_EQ(fs::path(p.jobs[0].run).filename(), "schwarz_p_L12_kc0");
  EXPECT_EQ(fs::path(p.jobs[3].run).filename(), "gyroid_L12_kc35");
  EXPECT_EQ(fs::path(p.jobs[7].scene).filename(), "gyroid_L16.h5");
  // L = 12 d_p against the config's 16: steps and outputs × √(12/16).
  EXPECT_EQ(p.jobs[0].config.run.steps, std::llround(3000 * std::sqrt(0.75)));
  EXPECT_EQ(p.jobs[0].config.run.output_every, std::llround(300 * std::sqrt(0.75)));
  EXPECT_EQ(p.jobs[4].config.run.steps, 3000);
  EXPECT_EQ(p.jobs[1].config.material.cohesion_energy_density, 35e3);
  for (const Job& j : p.jobs) EXPECT_FALSE(j.done || j.resume);
}

TEST(SweepPlan, ASizeTooSmallForTheShellIsRefusedOrFitted) {
  Scratch s;
  Request r = small_request(s.dir);
  r.sizes_dp = {10};
  EXPECT_THROW(plan(r), Error);
  r.fit_shell = true;
  const Plan p = plan(r);
  EXPECT_DOUBLE_EQ(p.jobs[0].config.shell.thickness, p.jobs[0].config.shell.cell_size / 6.0);
  ASSERT_EQ(p.notes.size(), 1u);
}

TEST(SweepPlan, AFinishedRunIsReusedAStoppedOneResumedAnotherRefused) {
  Scratch s;
  const Request r = small_request(s.dir);
  const Plan first = plan(r);
  config::SceneConfig made = first.jobs[0].config;
  made.run.checkpoint_every = 5.0;  // not a setting of the result
  fake_run(first.jobs[0], made, true);
  fake_run(first.jobs[1], first.jobs[1].config, false);
  const Plan second = plan(r);
  EXPECT_TRUE(second.jobs[0].done);
  EXPECT_TRUE(second.jobs[1].resume);
  EXPECT_FALSE(second.jobs[2].done || second.jobs[2].resume);

  config::SceneConfig other = first.jobs[2].config;
  other.run.steps += 1;
  fake_run(first.jobs[2], other, true);
  try {
    plan(r);
    ADD_FAILURE() << "a run with other settings was not refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("was made from another scene or with other settings"), std::string::npos);
  }
}

TEST(SweepPrepare, ARunThatDiedBeforeItsFirstCheckpointGoesAndEachRunGetsItsConfig) {
  Scratch s;
  const Plan p = plan(small_request(s.dir));
  const Job& dead = p.jobs[0];
  fs::create_directories(dead.run);
  write_text_atomically(fs::path(dead.run) / "config.toml",
                        "# scene: " + dead.scene + "\n" + config::to_toml(dead.config));
  prepare(p);
  EXPECT_FALSE(fs::exists(dead.run));
  for (const Job& j : p.jobs)
    EXPECT_EQ(config::to_toml(config::read_scene_config(j.run + ".toml")), config::to_toml(j.config));
}

}  // namespace
}  // namespace tpms::sweep
