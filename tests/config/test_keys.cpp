// The key table (config/keys.cpp) drives reading, checking and writing a config and its
// command-line settings: a config written reads back the same, a setting acts as the key in
// the file would, and every error names the key (or the option that set it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "common/error.hpp"
#include "config/keys.hpp"
#include "dem_test_support.hpp"

namespace tpms::config {
namespace {

using dem::test::error_of;

const std::filesystem::path kScenes = std::filesystem::path(TPMS_SOURCE_DIR) / "data" / "scenes";

TEST(KeyTable, EveryKeyIsDeclaredOnceWithItsTableAndHelp) {
  std::set<std::string> paths, options;
  for (const Key& k : keys()) {
    EXPECT_TRUE(paths.insert(k.path()).second) << k.path() << " declared twice";
    EXPECT_NE(std::string(k.help), "") << k.path() << " has no help";
    if (*k.option) {
      EXPECT_TRUE(options.insert(k.option).second) << "--" << k.option << " names two keys";
    }
    EXPECT_NE(std::find_if(tables().begin(), tables().end(), [&](const char* t) { return std::string(t) == k.table; }),
              tables().end());
    if (*k.replaces) {
      EXPECT_NE(find_key(std::string(k.table) + "." + k.replaces), nullptr) << k.path();
    }
  }
  EXPECT_EQ(find_key("run.steps")->option, std::string("steps"));
  EXPECT_EQ(find_key("run.nosuch"), nullptr);
}

TEST(KeyTable, EveryBundledSceneWritesTheConfigItReads) {
  for (const auto& entry : std::filesystem::directory_iterator(kScenes)) {
    const SceneConfig c = read_scene_config(entry.path());
    const std::string text = to_toml(c);
    const SceneConfig again = parse_scene_config(text, "again");
    EXPECT_EQ(to_toml(again), text) << entry.path();
  }
}

// The default scene as earlier versions of the program wrote it (a run directory's
// config.toml, the scene file's config), and run.reorder_every and run.realizations, the keys
// added since.
TEST(KeyTable, TheDefaultSceneIsWrittenAsBefore) {
  const std::string expected =
      "[cell]\ntype = \"schwarz_p\"\nsize = \"0.00135m\"\nthickness = \"0.00018m\"\nshell = \"levelset\"\n"
      "cells = \"1x1x1\"\n\n[bed]\ndiameter = \"4.5e-05m\"\npacking_fraction = 0.62\nseed = 1\nmax_overlap = 0.005\n"
      "kept_side = \"A\"\nkeep_unreachable_wall = false\n\n[material]\nyoungs_modulus = 2110000\n"
      "poisson_ratio = 0.3\ndensity = 7980\nfriction = 0.5\nrolling_friction = 0\nrestitution = 0.64\n"
      "cohesion_kJ_per_m3 = 0\ncoulomb_cap = \"repulsive\"\n\n[run]\ntime_step = 1e-06\nsteps = 136850\n"
      "output_every = 2737\nwall = \"particles\"\nvoxel = \"1.5e-05m\"\nskin = \"5e-06m\"\ncheckpoint_every = 600\n"
      "stop_at_rest = true\nalways_cohesion_kernel = false\nalways_rolling_kernel = false\n"
      "list_frozen_pairs = false\nreorder_every = 50\nrealizations = 1\n\n[protocol]\nup = \"[0, 0, 1]\"\n";
  EXPECT_EQ(to_toml(read_scene_config(kScenes / "default.toml")), expected);
}

TEST(KeyTable, AProtocolAndADistributionReadBackExactly) {
  const Settings s = {parse_set("protocol.up=[111]"),
                      parse_set("protocol.vibration_frequency=200"),
                      parse_set("protocol.vibration_peak_acceleration=5"),
                      parse_set("protocol.tilt=0.01:90,0.02:90"),
                      parse_set("protocol.rotation_rate=150"),
                      parse_set("protocol.tilt_axis=[1,0,0]")};
  const SceneConfig c = read_scene_config(kScenes / "powder_15_45.toml", s);
  EXPECT_TRUE(c.protocol.vibrates());
  EXPECT_EQ(c.protocol.tilt.size(), 2u);
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("# vibration_peak_acceleration = 5 (g)"), std::string::npos);
  EXPECT_NE(text.find("tilt = [[0.01, 90], [0.02, 90]]"), std::string::npos);
  // Read back, the peak acceleration is the amplitude it gave (the note goes), and from then on
  // the text is a fixed point.
  const SceneConfig again = parse_scene_config(text, "again");
  EXPECT_EQ(resolved_vibration(again).amplitude, resolved_vibration(c).amplitude);
  EXPECT_EQ(to_toml(again).find("# vibration_peak_acceleration"), std::string::npos);
  EXPECT_EQ(to_toml(parse_scene_config(to_toml(again), "again")), to_toml(again));
}

TEST(Settings, ASettingActsAsTheKeyInTheFile) {
  const SceneConfig base = read_scene_config(kScenes / "default.toml");
  const SceneConfig c =
      with_settings(base,
                    {parse_set("run.steps=1000"), parse_set("material.cohesion_kJ_per_m3=35"),
                     parse_set("run.wall=sdf"), parse_set("run.voxel=10um"), parse_set("run.stop_at_rest=false")},
                    "scene.h5");
  EXPECT_EQ(c.run.steps, 1000);
  EXPECT_EQ(c.material.cohesion_energy_density, 35e3);
  EXPECT_EQ(c.run.wall, WallKind::Sdf);
  EXPECT_EQ(c.run.voxel, 10e-6);
  EXPECT_FALSE(c.run.stop_at_rest);
  // A bare number is a length in millimetres, as in a file.
  EXPECT_EQ(with_settings(base, {parse_set("run.voxel=0.01")}, "s").run.voxel, 0.01e-3);
  // No settings: the config itself.
  EXPECT_EQ(to_toml(with_settings(base, {}, "s")), to_toml(base));
}

TEST(Settings, ErrorsNameTheKeyOrTheOptionThatSetIt) {
  const SceneConfig base = read_scene_config(kScenes / "default.toml");
  EXPECT_NE(error_of([] { parse_set("run.stepz=5"); }).find("--set run.stepz: unknown key (allowed: cell.stl"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_set("steps"); }).find("is not a setting"), std::string::npos);
  EXPECT_EQ(error_of([&] { with_settings(base, {parse_set("run.steps=0")}, "s"); }),
            "--set run.steps=0 is not allowed (allowed: >= 1)");
  EXPECT_EQ(error_of([&] {
              with_settings(base, {{"run.steps", "0", "--steps"}}, "s");
            }),
            "--steps 0 is not allowed (run.steps = 0; allowed: >= 1)");
  EXPECT_EQ(error_of([&] { with_settings(base, {parse_set("run.steps=many")}, "s"); }),
            "--set run.steps must be an integer");
  EXPECT_NE(error_of([&] {
              with_settings(base, {{"protocol.up", "[1x1]", "--up"}}, "s");
            }).find("--up = \"[1x1]\" is not a direction"),
            std::string::npos);
  EXPECT_EQ(error_of([&] {
              with_settings(base,
                            {{"protocol.vibration_frequency", "50", "--vibration-frequency"},
                             {"protocol.vibration_amplitude", "5um", "--vibration-amplitude"},
                             {"protocol.vibration_peak_acceleration", "2", "--vibration-peak-acceleration"}},
                            "s");
            }),
            "give one of --vibration-amplitude and --vibration-peak-acceleration, not both");
  // In the file, the key and the file are named.
  EXPECT_EQ(error_of([] { parse_scene_config("[cell]\n", "f.toml"); }), "f.toml: missing key cell.type");
}

TEST(Settings, TheLaterSettingOfAKeyWinsAndAScenesBedIsFixed) {
  const SceneConfig base = read_scene_config(kScenes / "default.toml");
  EXPECT_EQ(with_settings(base, {parse_set("run.steps=10"), {"run.steps", "20", "--steps"}}, "s").run.steps, 20);
  EXPECT_EQ(error_of([&] { with_run_settings(base, {parse_set("bed.seed=2")}, "s"); }),
            "--set bed.seed: the scene's [cell] and [bed] are fixed (pack another scene to change them)");
  EXPECT_EQ(with_run_settings(base, {parse_set("run.steps=30")}, "s").run.steps, 30);
  // An integer no double holds exactly is not taken for a number.
  EXPECT_EQ(error_of([&] { with_settings(base, {parse_set("material.friction=9007199254740993")}, "s"); }),
            "--set material.friction must be a number");
  // What no single key checks names the file and the settings.
  EXPECT_EQ(error_of([&] { with_settings(base, {parse_set("run.skin=1m")}, "s.h5"); }),
            "s.h5 with --set run.skin=1m: run.skin = 1 m is not allowed (allowed: 0 < skin <= d_p)");
}

// `packing_fraction = "poured"` (PHYSICS.md §10): the word or a number in range, written back as
// given; two poured beds are one bed only with one material, and a poured bed is not a bed at a
// number (the tools resolve it first).
TEST(KeyTable, APouredPackingFractionReadsWritesAndComparesAsOneBed) {
  const SceneConfig base = read_scene_config(kScenes / "default.toml");
  const SceneConfig poured = with_settings(base, {parse_set("bed.packing_fraction=poured")}, "s");
  EXPECT_TRUE(poured.poured_packing);
  EXPECT_NE(to_toml(poured).find("packing_fraction = \"poured\"\n"), std::string::npos);
  EXPECT_EQ(to_toml(parse_scene_config(to_toml(poured), "p.toml")), to_toml(poured));
  EXPECT_EQ(find_key("bed.packing_fraction")->value_text(poured), "\"poured\"");
  // A number given later is the bed's again.
  const SceneConfig number = with_settings(poured, {parse_set("bed.packing_fraction=0.58")}, "s");
  EXPECT_FALSE(number.poured_packing);
  EXPECT_EQ(number.packing_fraction, 0.58);
  EXPECT_NE(to_toml(number).find("packing_fraction = 0.58\n"), std::string::npos);
  EXPECT_EQ(error_of([&] { with_settings(base, {parse_set("bed.packing_fraction=pored")}, "s"); }),
            "--set bed.packing_fraction=\"pored\" is not allowed (allowed: > 0 and <= 0.63 or \"poured\")");
  EXPECT_EQ(error_of([&] { with_settings(base, {parse_set("bed.packing_fraction=0.7")}, "s"); }),
            "--set bed.packing_fraction=0.7 is not allowed (allowed: > 0 and <= 0.63 or \"poured\")");
  std::ifstream in(kScenes / "default.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("packing_fraction = 0.62"), 23, "packing_fraction = true");
  EXPECT_EQ(error_of([&] { parse_scene_config(text, "f.toml"); }),
            "f.toml: bed.packing_fraction must be a number or \"poured\"");
  EXPECT_FALSE(same_bed(poured, number));
  EXPECT_FALSE(same_bed(number, poured));
  EXPECT_TRUE(same_bed(poured, poured));
  SceneConfig cohesive = poured;
  cohesive.material.cohesion_energy_density = 35e3;
  EXPECT_FALSE(same_bed(poured, cohesive));
  SceneConfig cohesive_number = number;
  cohesive_number.material.cohesion_energy_density = 35e3;
  EXPECT_TRUE(same_bed(number, cohesive_number));
}

TEST(Settings, AnAmplitudeReplacesAPeakAccelerationAndTheOtherWayRound) {
  const SceneConfig base = read_scene_config(kScenes / "default.toml");
  const SceneConfig shaken = with_settings(
      base, {parse_set("protocol.vibration_frequency=100"), parse_set("protocol.vibration_peak_acceleration=2")}, "s");
  const SceneConfig by_amplitude = with_settings(shaken, {parse_set("protocol.vibration_amplitude=20um")}, "s");
  EXPECT_EQ(resolved_vibration(by_amplitude).amplitude, 20e-6);
  const SceneConfig by_peak = with_settings(by_amplitude, {parse_set("protocol.vibration_peak_acceleration=1")}, "s");
  EXPECT_EQ(by_peak.protocol.peak_acceleration, 1.0);
  EXPECT_EQ(by_peak.protocol.amplitude, 0.0);
}

TEST(Validate, ARangeIsCheckedOnAConfigMadeInCode) {
  SceneConfig c = read_scene_config(kScenes / "default.toml");
  c.run.output_every = 0;
  EXPECT_EQ(error_of([&] { validate(c); }), "run.output_every = 0 is not allowed (allowed: >= 1)");
  c = read_scene_config(kScenes / "default.toml");
  c.packing_fraction = 0.7;
  EXPECT_EQ(error_of([&] { validate(c); }), "bed.packing_fraction = 0.7 is not allowed (allowed: > 0 and <= 0.63)");
  EXPECT_EQ(between(0.0, 0.5, true, true).text(), "> 0 and < 0.5");
  EXPECT_FALSE(above(0.0).contains(std::nan("")));
}

}  // namespace
}  // namespace tpms::config
