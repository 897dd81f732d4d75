#pragma once
// A scene as a LIGGGHTS 3.8.0 case: the data file (SI units; atom type 1 the frozen
// wall, type 2 the trapped powder, as in the source study's files, so `tpms_dem import
// --liggghts` reads it back with its defaults) and an input script that runs the paper's
// in.evacuate protocol on it with this scene's material, time step, output interval and run
// length, printing the trapped count at every output to retention_liggghts.txt.
#include <filesystem>

#include "liggghts/data_file.hpp"
#include "packing/scene.hpp"

namespace tpms::liggghts {

// The source study's atom types: 1 frozen wall particles, 2 mobile powder.
inline constexpr liggghts::LammpsWriteTypes kStudyTypes{2, 1};

// The case directory's files that import-run reads (run_import.hpp); '*' is the step.
inline constexpr const char* kPowderDump = "post/powder.*.txt";
inline constexpr const char* kPaperDump = "post/paper.*.txt";
inline constexpr const char* kContactDump = "post/contacts.*.txt";
inline constexpr const char* kWallContactDump = "post/wall_contacts.*.txt";  // --wall sdf only
inline constexpr const char* kWallMesh = "shell_wall.stl";                   // --wall sdf only
inline constexpr const char* kCaseInfo = "case_info.txt";
inline constexpr const char* kPartStl = "part.stl";  // a part's scene only: its STL, as config.toml names it

// Writes dir/data.liggghts and dir/in.evacuate (dir must exist), with config.toml (the config
// given), case_info.txt (the scene's level-set levels and wall), run.sh (LIGGGHTS on N MPI
// processes), slurm.sh (a batch template) and post/ for the dumps import-run reads back. The script uses the config
// given (overrides applied), which may differ from the scene's in [run], cohesion and the
// protocol: the build orientation ([protocol] up: LIGGGHTS' gravity vector) and a vibration
// (the wall spheres moved by fix move variable, the cube by a moving region, the powder that
// leaves it deleted every few steps). A rotating part is refused.
// A config of N > 1 realizations (PHYSICS.md §11) is written as N such cases, realization_<i>/
// with realization i's time step, beside the ensemble's config.toml and a run.sh that runs them
// all (JOBS at once); import-run reads them back as one ensemble.
// Throws Error for what the export cannot write (a rotating part), before anything is written.
void check_exportable(const config::SceneConfig& config);
void export_liggghts(const packing::Scene& scene, const config::SceneConfig& config, const std::filesystem::path& dir);

}  // namespace tpms::liggghts
