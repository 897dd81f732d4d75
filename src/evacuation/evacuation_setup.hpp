#pragma once
// A scene turned into what the engine runs (PHYSICS.md §5.3–5.4): the trapped spheres mobile; with
// --wall particles the wall spheres frozen, with --wall sdf no wall spheres and the shell's
// mesh as a signed-distance wall shrunk by one radius; gravity on; the cube's faces open
// (a centre that leaves the cube is removed for good).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dem/simulation.hpp"
#include "packing/scene.hpp"
#include "surface/sdf_grid.hpp"

namespace tpms::evacuation {

struct EvacuationSetup {
  std::vector<dem::ParticleInit> particles;
  dem::SimulationConfig config;
  std::vector<std::shared_ptr<const dem::WallField>> walls;
  std::string wall_description;        // one line for the summary
  std::size_t sdf_start_contacts = 0;  // trapped spheres touching the SDF wall at t = 0
};

// The engine's settings for a config: material, time step, skin, switches, the removal box
// (the cube), and the protocol in the part's frame (PHYSICS.md §7): gravity −g·up, the vibration.
dem::SimulationConfig simulation_config(const config::SceneConfig& c, int threads);

// The SDF wall's grid (PHYSICS.md §5.4): the shell of a config (from its stored levels c2, c3)
// meshed, or a part's mesh (§5.8), turned into a narrow-band grid; progress(stage) reports the
// stages.
std::shared_ptr<const surface::SdfGrid> shell_sdf_grid(const config::SceneConfig& c, double c2, double c3,
                                                       const std::function<void(const std::string&)>& progress = {});

// The walls of a config and its stored levels (a restore needs them again); progress(stage)
// reports the SDF build.
std::vector<std::shared_ptr<const dem::WallField>> make_walls(
    const config::SceneConfig& c, double c2, double c3, const std::function<void(const std::string&)>& progress = {});

EvacuationSetup make_evacuation(const packing::Scene& scene, int threads,
                                const std::function<void(const std::string&)>& progress = {});
// With the walls of make_walls for the scene's config and levels, built before (an ensemble's
// realizations share them).
EvacuationSetup make_evacuation(const packing::Scene& scene, int threads,
                                std::vector<std::shared_ptr<const dem::WallField>> walls);

}  // namespace tpms::evacuation
