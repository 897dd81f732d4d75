#pragma once
// The subcommands of tpms_dem, one file each: each adds its options to the program's CLI11
// app and returns what it runs once the command line is parsed.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "config/scene_config.hpp"
#include "packing/scene.hpp"

namespace tpms::cli {

struct Context {
  std::string provenance;  // "tpms_dem VERSION, date, command line", stored with what it writes
  // This very program, for runs started as processes of their own (PATH, a build tree).
  std::string self = "/proc/self/exe";
};

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_pack(CLI::App& app, const Context& ctx);
Command add_evacuate(CLI::App& app, const Context& ctx);
Command add_sweep(CLI::App& app, const Context& ctx);
Command add_export(CLI::App& app, const Context& ctx);
Command add_openings(CLI::App& app, const Context& ctx);
Command add_import(CLI::App& app, const Context& ctx);
Command add_import_run(CLI::App& app, const Context& ctx);
Command add_contact_curve(CLI::App& app, const Context& ctx);
Command add_rest_check(CLI::App& app, const Context& ctx);
Command add_calibrate(CLI::App& app, const Context& ctx);
Command add_drain_map(CLI::App& app, const Context& ctx);

// Packs and carves the scene of a config with a progress bar and prints what it made (pack,
// sweep); a poured bed is poured first (with_poured_packing, at the config's cohesion and seed).
packing::Scene pack_scene(const config::SceneConfig& config, const std::string& provenance);

// c itself, or where its bed is `packing_fraction = "poured"` c at the packing fraction the poured
// test (PHYSICS.md §10, its default container and cloud) measures for c's powder at cohesion kc
// (J/m³) from the packing seed, printed with a progress bar. Throws Error where that bed is not at
// rest by the test's end.
config::SceneConfig with_poured_packing(config::SceneConfig c, double kc, std::uint64_t seed, int threads);

// A file of data/, as installed or in the source tree ("scenes/default.toml").
std::string installed_data(const std::string& relative);
// The default scene, as installed or in the source tree (the commands' default --config).
inline std::string default_scene() { return installed_data("scenes/default.toml"); }

// c with a user's part instead of its [cell] (PHYSICS.md §5.8): its wall thickness c's, L the
// part's box's longest edge, steps and outputs scaled so the run keeps its end in t*. A
// setting of cell.cells among `settings` is an Error.
config::SceneConfig with_stl_part(config::SceneConfig c, const std::string& stl, const config::Settings& settings);

}  // namespace tpms::cli
