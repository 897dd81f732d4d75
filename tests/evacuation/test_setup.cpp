// What the engine is built with comes from the config: every [run] key that the engine reads
// reaches dem::SimulationConfig (evacuation::simulation_config).
#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.hpp"
#include "evacuation/evacuation_setup.hpp"

namespace tpms::evacuation {
namespace {

TEST(Setup, TheRunKeysReachTheEngine) {
  const config::SceneConfig base =
      config::read_scene_config(std::filesystem::path(TPMS_SOURCE_DIR) / "data/scenes/test_small.toml");
  const dem::SimulationConfig d = simulation_config(base, 1);
  EXPECT_EQ(d.time_step, base.run.time_step);
  EXPECT_EQ(d.skin, base.run.skin);
  EXPECT_EQ(d.reorder_every, dem::SimulationConfig{}.reorder_every);
  const config::SceneConfig c = config::with_settings(
      base,
      {config::parse_set("run.reorder_every=0"), config::parse_set("run.skin=3um"),
       config::parse_set("run.always_rolling_kernel=true"), config::parse_set("run.list_frozen_pairs=true")},
      "test");
  const dem::SimulationConfig e = simulation_config(c, 2);
  EXPECT_EQ(e.reorder_every, 0);
  EXPECT_EQ(e.skin, 3e-6);
  EXPECT_FALSE(e.switches.cohesion);
  EXPECT_TRUE(e.switches.rolling);
  EXPECT_TRUE(e.switches.frozen_pairs);
  EXPECT_EQ(e.threads, 2);
  EXPECT_THROW(config::with_settings(base, {config::parse_set("run.reorder_every=-1")}, "test"), Error);
}

}  // namespace
}  // namespace tpms::evacuation
