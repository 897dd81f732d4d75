// LIGGGHTS data files as scenes: export followed by import gives the same scene,
// to the last printed digit; a file in units micro with the study's defaults gives
// data/scenes/default.toml's setup, moved onto the scene's cell; bad files are refused.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "liggghts/export.hpp"
#include "liggghts/import.hpp"
#include "scene_expect.hpp"

namespace tpms::liggghts {
namespace {

using namespace packing;
using namespace config;

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tpms_import_" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

SceneConfig small_config() { return read_scene_config(fs::path(TPMS_SOURCE_DIR) / "data/scenes/test_small.toml"); }

TEST(LiggghtsImport, ExportThenImportGivesTheSameScene) {
  const SceneConfig config = small_config();
  Scene scene = make_scene(config, "test");
  ASSERT_GT(scene.counts.trapped, 100u);
  ASSERT_GT(scene.counts.wall, 100u);
  // Some trapped spheres moving, so the Velocities section carries something back.
  scene.v.assign(scene.x.size(), Vec3::Zero());
  scene.omega.assign(scene.x.size(), Vec3::Zero());
  for (std::size_t i = 0; i < scene.counts.trapped; i += 7) {
    scene.v[i] = Vec3(1.0 / 3, -0.2, 1e-3 * static_cast<double>(i));
    scene.omega[i] = Vec3(10, 1.0 / 7, -3);
  }
  const fs::path dir = scratch("round_trip");
  liggghts::export_liggghts(scene, config, dir);

  // The study's convention in both files: type 1 the frozen wall, type 2 the powder.
  const std::string script = slurp(dir / "in.evacuate");
  EXPECT_NE(script.find("group wall type 1\n"), std::string::npos) << script;
  EXPECT_NE(script.find("group powder type 2\n"), std::string::npos) << script;

  LiggghtsImportOptions o;  // default types: 1 frozen, the others mobile
  o.config = config;
  const ImportedScene back = import_liggghts(dir / "data.liggghts", o, "import test");
  const Scene& s = back.scene;
  EXPECT_EQ(back.data.atom_types, 2);
  for (std::size_t i = 0; i < back.data.type.size(); ++i)
    ASSERT_EQ(back.data.type[i], back.data.particles[i].frozen ? 1 : 2) << i;
  packing::test::expect_same_scene(s, scene);
  EXPECT_EQ(s.counts.wall, scene.counts.wall);
  EXPECT_EQ(back.frozen_with_velocity, 0u);
  // The bed the packer made: no overlap deeper than its target, as pack reports.
  EXPECT_LE(s.bed.deepest_overlap, config.max_overlap);
  EXPECT_GT(s.bed.mean_coordination, 3.0);
  EXPECT_NE(s.provenance.find("data.liggghts"), std::string::npos);

  // And through the scene file.
  write_scene(dir / "back.h5", s);
  const Scene r = read_scene(dir / "back.h5");
  EXPECT_EQ(r.x, scene.x);
  EXPECT_EQ(r.v, scene.v);
  EXPECT_EQ(r.omega, scene.omega);

  // With the study's defaults instead of the config, this small cell is refused: a 4 d_p
  // shell does not fit a 16 d_p cell, and the error says so.
  try {
    import_liggghts(dir / "data.liggghts", LiggghtsImportOptions{}, "import test");
    ADD_FAILURE() << "the study's defaults accepted a 0.72 mm cell";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("study's defaults do not fit"), std::string::npos) << e.what();
  }
  fs::remove_all(dir.parent_path());
}

// The study's kind of file: units micro, a box [0, L]^3, type 1 wall, type 2 powder, image
// flags, comments and a Velocities section.
TEST(LiggghtsImport, MicroUnitsWithTheStudysDefaults) {
  const fs::path dir = scratch("micro");
  std::ofstream(dir / "cell.data") << "LIGGGHTS data file in units micro\n"
                                      "# a comment line\n"
                                      "4 atoms   # two of each\n"
                                      "2 atom types\n"
                                      "\n"
                                      "0 1350 xlo xhi\n0 1350 ylo yhi\n0 1350 zlo zhi\n\n"
                                      "Atoms # granular\n\n"
                                      "10 1 45 7.98 675 675 100\n"
                                      "11 2 45 7.98 675 675 675 0 0 0\n"
                                      "\n"
                                      "12 2 45 7.98 700 650 1350   # on the top face\n"
                                      "13 1 40 7.98 0 0 0\n"
                                      "\nVelocities\n\n"
                                      "10 0 0 0 0 0 0\n11 0.5 0 -1 0.25 0 0\n12 0 0 0 0 0 0\n13 0 1 0 0 0 0\n";
  LiggghtsImportOptions o;
  o.units = liggghts::LammpsUnits::Micro;
  const ImportedScene in = import_liggghts(dir / "cell.data", o, "micro test");
  const Scene& s = in.scene;

  // The config is data/scenes/default.toml's, L = 1350 µm = 30 d_p.
  const SceneConfig expected = read_scene_config(fs::path(TPMS_SOURCE_DIR) / "data/scenes/default.toml");
  EXPECT_EQ(to_toml(s.config), to_toml(expected));
  EXPECT_EQ(s.config.run.steps, 136850);
  EXPECT_EQ(s.config.run.output_every, 2737);
  EXPECT_EQ(in.data.density, 7980.0);  // 7.98 pg/µm³ = 7.98 g/cm³

  // Trapped (type 2) first, then the wall, each in the file's order; the box [0, L]^3 moved
  // onto [-a, a]^3.
  ASSERT_EQ(s.id, (std::vector<std::int64_t>{11, 12, 10, 13}));
  EXPECT_EQ(s.counts.trapped, 2u);
  EXPECT_EQ(s.counts.wall, 2u);
  EXPECT_EQ(s.role, (std::vector<Role>{Role::Trapped, Role::Trapped, Role::Wall, Role::Wall}));
  const double a = 0.675e-3;
  const Vec3 want[4] = {Vec3(0, 0, 0), Vec3(25e-6, -25e-6, a), Vec3(0, 0, 100e-6 - a), Vec3(-a, -a, -a)};
  for (int k = 0; k < 4; ++k) EXPECT_LT((s.x[k] - want[k]).norm(), 1e-18) << k;
  EXPECT_EQ(s.radius[0], 22.5e-6);
  EXPECT_EQ(s.radius[3], 20e-6);  // wall spheres keep their own diameter
  // Velocities: µm/µs is m/s; rad/µs is 10^6 rad/s; the wall is at rest.
  ASSERT_EQ(s.v.size(), 4u);
  EXPECT_EQ(s.v[0], Vec3(0.5, 0, -1));
  EXPECT_EQ(s.omega[0], Vec3(0.25e6, 0, 0));
  EXPECT_EQ(s.v[3], Vec3::Zero());
  EXPECT_EQ(in.frozen_with_velocity, 1u);

  // The same file read as SI: its density is 1000 times too small, and the error says why.
  try {
    import_liggghts(dir / "cell.data", LiggghtsImportOptions{}, "si test");
    ADD_FAILURE() << "a micro file was accepted as SI";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("line 12"), std::string::npos) << what;
    EXPECT_NE(what.find("--units micro"), std::string::npos) << what;
  }
  fs::remove_all(dir.parent_path());
}

// Mobile spheres of several diameters and no config: the study's defaults with the file's own
// size table, by volume, whose volume median is d_p.
TEST(LiggghtsImport, SeveralSizesWithTheStudysDefaultsBecomeTheFilesTable) {
  const fs::path dir = scratch("sizes");
  std::ofstream(dir / "cell.data") << "three sizes in units micro\n5 atoms\n2 atom types\n"
                                      "0 1350 xlo xhi\n0 1350 ylo yhi\n0 1350 zlo zhi\n\nAtoms\n\n"
                                      "1 2 45 7.98 675 675 100\n2 2 30 7.98 675 675 675\n3 2 45 7.98 700 650 900\n"
                                      "4 2 20 7.98 100 100 100\n5 1 60 7.98 0 0 0\n";
  LiggghtsImportOptions o;
  o.units = liggghts::LammpsUnits::Micro;
  const Scene s = import_liggghts(dir / "cell.data", o, "sizes test").scene;
  ASSERT_TRUE(s.config.sizes.has_value());
  const SizeDistribution& d = *s.config.sizes;
  ASSERT_TRUE(d.is_table());
  EXPECT_EQ(d.sizes(), (std::vector<double>{20e-6, 30e-6, 45e-6}));  // the wall's 60 µm is not powder
  const double v20 = 20.0 * 20 * 20, v30 = 30.0 * 30 * 30, v45 = 2 * 45.0 * 45 * 45, total = v20 + v30 + v45;
  ASSERT_EQ(d.volume_fractions().size(), 3u);
  EXPECT_NEAR(d.volume_fractions()[0], v20 / total, 1e-12);
  EXPECT_NEAR(d.volume_fractions()[1], v30 / total, 1e-12);
  EXPECT_NEAR(d.volume_fractions()[2], v45 / total, 1e-12);
  EXPECT_EQ(s.config.diameter, 45e-6);  // 84 % of the volume is in 45 µm spheres
  EXPECT_EQ(s.radius[1], 15e-6);
  // The scene file keeps the table.
  write_scene(dir / "s.h5", s);
  EXPECT_EQ(to_toml(read_scene(dir / "s.h5").config), to_toml(s.config));
  fs::remove_all(dir.parent_path());
}

TEST(LiggghtsImport, RefusesWhatDoesNotDescribeTheScene) {
  const fs::path dir = scratch("refused");
  // expect(file text, what the error must say, options): line 1 is the title.
  const auto expect = [&](const std::string& text, const std::string& needle, const LiggghtsImportOptions& o) {
    std::ofstream(dir / "f.data") << text;
    try {
      import_liggghts(dir / "f.data", o, "t");
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const auto file = [](const std::string& z_side, const std::string& atom_3) {
    return "title\n3 atoms\n2 atom types\n-3.6e-4 3.6e-4 xlo xhi\n-3.6e-4 3.6e-4 ylo yhi\n" + z_side +
           " zlo zhi\nAtoms\n1 1 4.5e-5 7980 0 0 0\n2 2 4.5e-5 7980 1e-4 0 0\n" + atom_3 + "\n";
  };
  const std::string cube = "-3.6e-4 3.6e-4", good_atom = "3 2 4.5e-5 7980 0 1e-4 0";
  LiggghtsImportOptions with_config;
  with_config.config = small_config();
  // The good file is accepted.
  std::ofstream(dir / "good.data") << file(cube, good_atom);
  EXPECT_EQ(import_liggghts(dir / "good.data", with_config, "t").scene.counts.trapped, 2u);

  expect(
      file(cube, "3 2 5e-5 7980 0 1e-4 0"),
      "line 10: diameter 50 um differs from 45 um on line 9: the mobile spheres have 2 diameters, but the config's bed has one",
      with_config);
  LiggghtsImportOptions narrow = with_config;
  narrow.config->sizes = SizeDistribution::table({40e-6, 45e-6, 48e-6}, {0.25, 0.5, 0.25});
  expect(file(cube, "3 2 5e-5 7980 0 1e-4 0"),
         "line 10: diameter 50 um is outside the config's size distribution (40 um to 48 um)", narrow);
  expect(file("-3.6e-4 4.6e-4", good_atom), "the box is 0.72 mm x 0.72 mm x 0.82 mm", with_config);
  expect(file("-3.6e-4 4.6e-4", good_atom), "not a cube", LiggghtsImportOptions{});
  LiggghtsImportOptions big_spheres = with_config;
  big_spheres.config->diameter = 50e-6;
  expect(file(cube, good_atom),
         "line 9: the mobile spheres' diameter 45 um differs from the config's bed diameter 50 um", big_spheres);
  LiggghtsImportOptions all_frozen = with_config;
  all_frozen.frozen_types = {1, 2};
  expect(file(cube, good_atom), "no atom is of a mobile type", all_frozen);
  LiggghtsImportOptions light = with_config;
  light.config->material.density = 2500;
  expect(file(cube, good_atom), "line 8: density 7980 kg/m^3 differs from the material's 2500 kg/m^3", light);
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace tpms::liggghts
