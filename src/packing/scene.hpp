#pragma once
// A scene (docs/DESIGN.md "One data path"): the carved bed, the config it was made from, the shell's
// resolved levels and provenance. It is the only thing that passes from packing to the
// engine, and it is a file (HDF5) as well as a struct.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "config/scene_config.hpp"
#include "packing/carve.hpp"
#include "packing/random_bed.hpp"
#include "surface/shell.hpp"

namespace tpms::packing {

struct Scene {
  config::SceneConfig config;
  double c2 = 0.0, c3 = 0.0;  // the level-set band's levels (0 for a distance shell)
  std::vector<std::int64_t> id;
  std::vector<Vec3> x;         // trapped spheres first, then wall spheres (m)
  std::vector<double> radius;  // (m)
  std::vector<Role> role;
  // Initial velocities (m/s) and angular velocities (rad/s), parallel to x; empty: all at
  // rest, as a packed scene is. An imported data file's Velocities section lands here (wall
  // spheres stay at rest whatever the file says).
  std::vector<Vec3> v, omega;
  BedStats bed;
  CarveCounts counts;
  std::string provenance;  // tool, version, date, command line
};

// Packs the bed of the config and carves it with its shell. progress(stage, fraction done).
Scene make_scene(const config::SceneConfig& config, const std::string& provenance,
                 const std::function<void(const std::string&, double)>& progress = {});

// The scene's shell from its resolved levels, without calibrating again (a level-set band of
// a type with the mean-thickness rule takes seconds to calibrate); a distance shell from its
// spec.
surface::Shell stored_shell(const config::SceneConfig& config, double c2, double c3);

// What carving and the leak watch use: that shell, or a part's solid (PHYSICS.md §5.8) with its
// wall thickness, distances reaching past the wall reach of the bed's largest diameter.
std::shared_ptr<const surface::Regions> stored_regions(const config::SceneConfig& config, double c2, double c3);

// Written under a temporary name, renamed when complete.
void write_scene(const std::filesystem::path& path, const Scene& scene);
// Throws Error "'path' is not a scene file" (or names what is missing or inconsistent).
Scene read_scene(const std::filesystem::path& path);
// Only the config of the scene file at path (checked as read_scene checks it), not its particles.
config::SceneConfig scene_file_config(const std::filesystem::path& path);

}  // namespace tpms::packing
