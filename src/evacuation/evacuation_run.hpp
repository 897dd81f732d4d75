#pragma once
// One evacuation run into a run directory (docs/DESIGN.md "One data path"):
//   config.toml        the resolved scene config (overrides applied)
//   retention.csv      one row per output (retention.hpp)
//   retention_cells.csv  the same rows for each cell of the array (cell_retention.hpp)
//   snapshots/, snapshots.xdmf, wall.h5, wall.xdmf   (snapshots.hpp)
//   paper_times/slice_<k>.csv, histogram_<k>.csv    at the paper's six times (diagnostics.hpp)
//   checkpoint.bin, checkpoint.state   written every run.checkpoint_every seconds of wall
//                                      time and on SIGINT/SIGTERM
//   summary.json       at the end
// A run stopped in any way (even kill -9) continues with resume_evacuation from its last
// checkpoint and writes the same retention.csv and retention_cells.csv, bit for bit, as an uninterrupted run.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "packing/scene.hpp"

namespace tpms::evacuation {

struct RunResult {
  bool complete = false;  // false: stopped by a signal, checkpoint saved
  double final_retention = 0.0;
  std::filesystem::path run_dir;
};

// The scene's config may differ from the one stored in it only in [material], [run] and
// [protocol] (a --config, the command-line overrides). Throws Error if run_dir exists and is not empty, or cannot
// be written.
RunResult run_evacuation(const packing::Scene& scene, const config::SceneConfig& config,
                         const std::filesystem::path& scene_path, const std::filesystem::path& run_dir, int threads);
// steps: a later end than the run's (its config's [run] steps), to take a run, stopped or
// finished, further; the result is the run that had been asked for with that end from the start
// (retention.csv the same, bit for bit). A run that ended at rest, or whose end is off its
// output schedule (steps not a multiple of output_every), is not taken further.
RunResult resume_evacuation(const std::filesystem::path& run_dir, int threads,
                            std::optional<std::int64_t> steps = std::nullopt);

// Creates run_dir, or checks that it is an empty, writable directory. Throws Error otherwise;
// hint says what to do when it is not empty.
void prepare_run_dir(const std::filesystem::path& run_dir, const std::string& hint);

}  // namespace tpms::evacuation
