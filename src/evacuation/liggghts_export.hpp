#pragma once
// A scene as a LIGGGHTS 3.8.0 case (issue 4): the data file (atom type 1 trapped, type 2
// wall, SI units) and an input script that runs the paper's in.evacuate protocol on it with
// this scene's material, time step, output interval and run length, printing the trapped
// count at every output to retention_liggghts.txt.
#include <filesystem>

#include "packing/scene.hpp"

namespace tpms::evacuation {

// Writes dir/data.liggghts and dir/in.evacuate (dir must exist). The script uses the config
// given (overrides applied), which may differ from the scene's in [run] and cohesion.
void export_liggghts(const packing::Scene& scene, const packing::SceneConfig& config,
                     const std::filesystem::path& dir);

}  // namespace tpms::evacuation
