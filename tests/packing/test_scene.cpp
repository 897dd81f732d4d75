// Scene configs (TOML) and scene files (HDF5): what is written is read back exactly.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "packing/scene.hpp"
#include "scene_expect.hpp"

namespace tpms::packing {
using namespace config;
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tpms_scene_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(SceneConfig, BundledConfigsParseAndRoundTrip) {
  int configs = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(TPMS_SOURCE_DIR) / "data/scenes")) {
    if (e.path().extension() != ".toml") continue;
    ++configs;
    const std::string name = e.path().filename().string();
    const SceneConfig c = read_scene_config(e.path());
    const SceneConfig back = parse_scene_config(to_toml(c), "round trip");
    EXPECT_EQ(to_toml(back), to_toml(c)) << name;
    EXPECT_EQ(back.shell.cell_size, c.shell.cell_size) << name;
    EXPECT_EQ(back.material.cohesion_energy_density, c.material.cohesion_energy_density) << name;
    EXPECT_EQ(back.material.coulomb_cap, c.material.coulomb_cap) << name;
  }
  EXPECT_GE(configs, 8);
  const SceneConfig paper = read_scene_config(fs::path(TPMS_SOURCE_DIR) / "data/scenes/paper_schwarz_p.toml");
  EXPECT_EQ(paper.shell.cell_size, 4.5e-3);  // L = 100 d_p
  EXPECT_EQ(paper.diameter, 45e-6);
  EXPECT_EQ(paper.run.steps, 250000);
  EXPECT_EQ(paper.run.output_every, 5000);
  EXPECT_EQ(paper.material.youngs_modulus, 2.11e6);
}

TEST(SceneConfig, AProtocolIsResolvedWrittenAndReadBackExactly) {
  const std::string base = to_toml(read_scene_config(fs::path(TPMS_SOURCE_DIR) / "data/scenes/test_small.toml"));
  const auto with = [&](const std::string& protocol) {
    std::string text = base;
    text.replace(text.find("[protocol]"), std::string::npos, "[protocol]\n" + protocol);
    return parse_scene_config(text, "protocol");
  };
  // The default: the study's orientation, no vibration, and [protocol] up = [0, 0, 1] written.
  const SceneConfig plain = read_scene_config(fs::path(TPMS_SOURCE_DIR) / "data/scenes/test_small.toml");
  EXPECT_EQ(plain.protocol.up, Vec3(0, 0, 1));
  EXPECT_FALSE(plain.protocol.vibrates());
  // Miller indices and numbers give the same unit directions.
  EXPECT_EQ(parse_direction("[1-10]", "d"), Vec3(1, -1, 0).normalized());
  EXPECT_EQ(parse_direction("[-1-1-1]", "d"), parse_direction("[-1, -1, -1]", "d"));
  const SceneConfig c = with(
      "up = \"[111]\"\nvibration_frequency = 200\nvibration_peak_acceleration = 5\n"
      "vibration_start = 0.001\nvibration_sweep_to = 400\n");
  const double run_end = static_cast<double>(c.run.steps) * c.run.time_step;
  const dem::Vibration v = c.protocol.vibration(run_end);
  EXPECT_EQ(v.direction, Vec3(1, 1, 1).normalized());                                   // along up unless given
  EXPECT_NEAR(v.amplitude * std::pow(2 * std::numbers::pi * 200, 2), 5 * 9.81, 1e-12);  // Γg = A(2πf₀)²
  EXPECT_EQ(v.stop, run_end);                                                           // unset: the run's end
  EXPECT_EQ(v.sweep_to, 400);
  // config.toml holds the resolved values (the peak acceleration as given only as a comment),
  // and reads back to the same run and the same text.
  const SceneConfig back = parse_scene_config(to_toml(c), "round trip");
  EXPECT_NE(to_toml(c).find("# vibration_peak_acceleration = 5 (g)"), std::string::npos);
  EXPECT_EQ(to_toml(parse_scene_config(to_toml(back), "again")), to_toml(back));
  const dem::Vibration w = back.protocol.vibration(run_end);
  EXPECT_EQ(w.amplitude, v.amplitude);
  EXPECT_EQ(w.direction, v.direction);
  EXPECT_EQ(w.stop, v.stop);
  EXPECT_EQ(back.protocol.up, c.protocol.up);
}

TEST(SceneConfig, ARotationProgrammeIsResolvedWrittenAndReadBackExactly) {
  const std::string base = to_toml(read_scene_config(fs::path(TPMS_SOURCE_DIR) / "data/scenes/test_small.toml"));
  std::string text = base;
  text.replace(text.find("[protocol]"), std::string::npos,
               "[protocol]\nup = \"[011]\"\nrotation_rate = 120\ntilt_axis = [1, 0, 0]\n"
               "tilt = [[0.0005, 90], [0.001, 90.0], [0.0015, -45.5]]\n");
  const SceneConfig c = parse_scene_config(text, "rotation");
  EXPECT_TRUE(c.protocol.rotates());
  const dem::Rotation r = resolved_rotation(c);
  EXPECT_EQ(r.spin_axis, Vec3(0, 1, 1).normalized());  // along up unless given
  EXPECT_NEAR(r.spin_rate, 120 * 2 * std::numbers::pi / 60, 1e-15);
  ASSERT_EQ(r.tilt.size(), 3u);
  EXPECT_NEAR(r.tilt[2].angle, -45.5 * std::numbers::pi / 180, 1e-15);
  const surface::Box cube = surface::clip_box(c.shell);
  EXPECT_EQ(r.centre, Vec3(0.5 * (cube.lo + cube.hi)));  // the cell's centre
  const SceneConfig back = parse_scene_config(to_toml(c), "round trip");
  EXPECT_EQ(back.protocol.tilt, c.protocol.tilt);
  EXPECT_EQ(back.protocol.rotation_rate, c.protocol.rotation_rate);
  EXPECT_EQ(resolved_rotation(back).spin_axis, r.spin_axis);
  EXPECT_EQ(to_toml(parse_scene_config(to_toml(back), "again")), to_toml(back));
  // The text form of the command line gives the same keys.
  EXPECT_EQ(parse_tilt("0.0005:90,0.001:90.0,0.0015:-45.5", "--tilt"), c.protocol.tilt);
  EXPECT_THROW(parse_tilt("0.002:90,", "--tilt"), Error);
  EXPECT_THROW(parse_tilt("0.002;90", "--tilt"), Error);
}

// test_small.toml with its [bed] diameter replaced by `sizes`.
std::string small_with_sizes(const std::string& sizes) {
  std::ifstream in(fs::path(TPMS_SOURCE_DIR) / "data/scenes/test_small.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("diameter = \"45um\"");
  return text.replace(at, text.find('\n', at) - at, sizes);
}

TEST(SceneConfig, ASizeDistributionIsWrittenAndReadBackExactly) {
  for (const char* sizes : {"d10 = \"20um\"\nd50 = \"30um\"\nd90 = \"44um\"",
                            "d10 = \"20um\"\nd50 = \"30um\"\nd90 = \"44um\"\nd_min = \"15um\"\nd_max = \"45um\"",
                            "sizes = [\"15um\", \"30um\", 0.045]\nfractions = [0.2, 0.5, 0.3]"}) {
    const SceneConfig c = parse_scene_config(small_with_sizes(sizes), "sizes");
    ASSERT_TRUE(c.sizes) << sizes;
    EXPECT_EQ(c.diameter, c.sizes->reference_diameter());
    const SceneConfig back = parse_scene_config(to_toml(c), "round trip");
    EXPECT_EQ(to_toml(back), to_toml(c)) << sizes;
    EXPECT_EQ(back.diameter, c.diameter);
    EXPECT_EQ(back.sizes->d_min(), c.sizes->d_min());
    EXPECT_EQ(back.sizes->d_max(), c.sizes->d_max());
    EXPECT_EQ(back.sizes->sigma(), c.sizes->sigma());
  }
  const SceneConfig table =
      parse_scene_config(small_with_sizes("sizes = [\"15um\", \"30um\", 0.045]\nfractions = [0.2, 0.5, 0.3]"), "t");
  EXPECT_EQ(table.diameter, 30e-6);
  EXPECT_DOUBLE_EQ(table.sizes->sizes()[2], 45e-6);  // a bare number is in mm
  // One way only, and every size must fit the cell.
  for (const auto& [sizes, message] : std::vector<std::pair<std::string, std::string>>{
           {"diameter = \"45um\"\nd50 = \"30um\"", "must give the size one way"},
           {"d10 = \"20um\"\nd50 = \"30um\"", "missing key bed.d90"},
           {"sizes = [\"15um\"]", "missing key bed.fractions"},
           {"sizes = \"15um\"\nfractions = [1]", "bed.sizes must be a list of lengths"},
           {"d10 = \"20um\"\nd50 = \"30um\"\nd90 = \"44um\"\nd_max = \"200um\"", "the largest diameter"},
           {"d10 = \"40um\"\nd50 = \"30um\"\nd90 = \"44um\"", "bad: bed.d10 = 40 um"},
           {"sizes = [\"30um\"]\nfractions = [1]\nd_min = \"15um\"", "they go with bed.d10, bed.d50 and bed.d90 only"},
           {"d10 = \"2um\"\nd50 = \"30um\"\nd90 = \"44um\"\nd_min = \"0.01um\"\nd_max = \"50um\"",
            "million spheres (allowed: up to 100 million for a bed"}}) {
    try {
      const SceneConfig c = parse_scene_config(small_with_sizes(sizes), "bad");
      validate(c);
      check_bed_size(c);  // before packing (make_scene), not on reading
      ADD_FAILURE() << "accepted: " << sizes;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

TEST(Scene, ASizeDistributionGivesEverySphereItsOwnDiameter) {
  const SceneConfig c = parse_scene_config(
      small_with_sizes("d10 = \"30um\"\nd50 = \"40um\"\nd90 = \"52um\"\nd_min = \"25um\"\nd_max = \"60um\""), "sizes");
  const Scene s = make_scene(c, "test");
  double smallest = 1.0, largest = 0.0;
  for (const double r : s.radius) smallest = std::min(smallest, 2 * r), largest = std::max(largest, 2 * r);
  std::printf("%zu trapped, %zu wall; diameters %.2f-%.2f um, d_p %.2f um\n", s.counts.trapped, s.counts.wall,
              1e6 * smallest, 1e6 * largest, 1e6 * c.diameter);
  EXPECT_GE(smallest, 25e-6);
  EXPECT_LE(largest, 60e-6);
  EXPECT_LT(smallest, 27e-6);  // the spheres span the range
  EXPECT_GT(largest, 57e-6);
  const fs::path path = scratch("sizes.h5");
  write_scene(path, s);
  const Scene r = read_scene(path);
  EXPECT_EQ(r.radius, s.radius);
  EXPECT_EQ(r.config.diameter, c.diameter);
  EXPECT_EQ(to_toml(r.config), to_toml(c));
  fs::remove_all(path.parent_path());
}

TEST(Scene, WrittenAndReadBackExactly) {
  SceneConfig c = read_scene_config(fs::path(TPMS_SOURCE_DIR) / "data/scenes/test_small.toml");
  const Scene s = make_scene(c, "test");
  const fs::path path = scratch("s.h5");
  write_scene(path, s);
  const Scene r = read_scene(path);
  test::expect_same_scene(r, s);
  EXPECT_EQ(r.counts.wall_dropped, s.counts.wall_dropped);
  EXPECT_EQ(r.bed.packing_fraction, s.bed.packing_fraction);
  EXPECT_EQ(r.provenance, "test");
  fs::remove_all(path.parent_path());
}

TEST(Scene, RefusesFilesThatAreNotScenes) {
  const fs::path text = scratch("text.h5");
  std::ofstream(text) << "not hdf5";
  EXPECT_THROW(read_scene(text), Error);
  EXPECT_THROW(read_scene(scratch("missing.h5")), Error);
  fs::remove_all(text.parent_path());
}

}  // namespace
}  // namespace tpms::packing
