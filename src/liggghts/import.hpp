#pragma once
// A LIGGGHTS data file as a scene, so that an existing LIGGGHTS case (the source
// study's read_TPMS_P.liggghts, or what `tpms_dem export --liggghts` wrote) runs here too.
//
// The frozen atom types become the wall spheres, the mobile ones the trapped powder (trapped
// first, each in the file's order, ids kept). The cell is the data file's box, moved so that
// it is the scene's [-a, a]^3 (positions move with it; a box already centred on the origin,
// as exported ones are, is not moved at all). The material, shell and run come from a scene
// config, which must agree with the file (cell size, d_p, density), or else from the study's
// defaults (study_config below).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "liggghts/data_file.hpp"
#include "packing/scene.hpp"

namespace tpms::liggghts {

struct LiggghtsImportOptions {
  liggghts::LammpsUnits units = liggghts::LammpsUnits::Si;
  std::vector<int> frozen_types{1};           // the study's: type 1 is the wall
  std::vector<int> mobile_types;              // empty: every other type
  std::optional<config::SceneConfig> config;  // empty: study_config(box edge, the file's d_p)
};

struct ImportedScene {
  packing::Scene scene;
  liggghts::LammpsData data;             // the file as read (SI)
  std::size_t frozen_with_velocity = 0;  // frozen atoms the file gave a velocity; at rest here
};

// The source study's setup for a cell of edge L and spheres of diameter d_p: the paper's
// material (PHYSICS.md §1), a Schwarz-P level-set shell 4 d_p thick, side A kept, and its protocol
// (PHYSICS.md §5): Δt = 1 µs, an output every t/√(2L/g) = 0.165 and 50 outputs (t/√(2L/g) = 8.25).
// For L = 1.35 mm, d_p = 45 µm this is data/scenes/default.toml.
config::SceneConfig study_config(double cell_size, double diameter);

// Throws Error naming the file (and the line, for anything one line is wrong about).
ImportedScene import_liggghts(const std::filesystem::path& file, const LiggghtsImportOptions& options,
                              const std::string& provenance);

}  // namespace tpms::liggghts
