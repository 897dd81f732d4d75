#pragma once
// A LIGGGHTS run of a case written by `tpms_dem export --liggghts`, read back as a tpms_dem run
// directory (evacuation_run.hpp: config.toml, retention.csv, snapshots with their XDMF index,
// wall.h5, paper_times/, summary.json), so figures.py and every downstream tool read a cluster
// run as they read a run of this engine.
//
// What it reads from the case directory:
//   config.toml, case_info.txt, data.liggghts   what export wrote (the config, the scene's
//                                               level-set levels, the wall spheres)
//   post/powder.<step>.txt                      the powder at every output (dump custom)
//   post/paper.<step>.txt, post/contacts.<step>.txt   at the paper's six times, the powder and
//                                               every touching pair (dump local of
//                                               compute pair/gran/local id force delta)
//   post/wall_contacts.<step>.txt               with --wall sdf (a mesh wall), its contacts
//                                               there (compute wall/gran/local pos id force delta)
//   log.liggghts (or log.lammps)                the run's loop times, MPI processes, neighbour
//                                               list builds
// A vibrated case's positions and velocities are taken into the part's frame (x − u(t),
// v − u̇(t), PHYSICS.md §7), as this engine reports them, and a sphere is present when its
// centre is in the cube (LIGGGHTS' count(powder,cube)). Pairs of two wall spheres, and pairs
// with a sphere no longer present, are not contacts of the powder and are left out.
// The kinetic energy is that of the present spheres, ½mv² + ½(2/5 m R²)ω², in the part's frame.
// A run whose dumps stop before the config's last step is read as far as it got, and has no
// summary.json (as a stopped tpms_dem run). An exported ensemble (realization_<i>/ cases) is
// read as an ensemble run directory (evacuation/realizations.hpp): each realization imported,
// the band and summary.json once all have finished; `evacuate --resume` does not take it on.
#include <cstdint>
#include <filesystem>

namespace tpms::liggghts {

struct RunImport {
  std::size_t outputs = 0;       // rows of retention.csv
  std::int64_t last_step = 0;    // the last step dumped
  bool complete = false;         // it reached the config's last step: summary.json written
  double final_retention = 0.0;  // % at the last step
  int processes = 0;             // MPI processes the log names
  int realizations = 1;          // an ensemble's: final_retention is their median
};

// Throws Error naming the file (and line) that is missing or that it does not understand, or a
// run directory that exists and is not empty; nothing is left behind then.
RunImport import_liggghts_run(const std::filesystem::path& case_dir, const std::filesystem::path& run_dir);

}  // namespace tpms::liggghts
