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
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dem/wall_field.hpp"
#include "packing/scene.hpp"

namespace tpms::evacuation {

struct RunResult {
  bool complete = false;         // false: stopped by a signal, checkpoint saved
  double final_retention = 0.0;  // an ensemble's: the median (realizations.hpp)
  std::filesystem::path run_dir;
  int realizations = 1;
  double final_min = 0.0, final_max = 0.0;  // an ensemble's lowest and highest final retention
};

// What a run shares with the other realizations of its ensemble in one process
// (realizations.hpp): the walls and the shell's or part's regions (the leak watch's), built once;
// its progress, told to the ensemble instead of drawn; the stop signals, which the ensemble
// catches (StopSignals) for all of them; and a cancel flag: once another realization has failed,
// the run checkpoints and returns incomplete, as on a signal.
struct RunShare {
  std::vector<std::shared_ptr<const dem::WallField>> walls;
  std::shared_ptr<const surface::Regions> regions;
  std::function<void(double fraction, const std::string& text)> progress;
  std::shared_ptr<const std::atomic<bool>> cancel;
};

// SIGINT and SIGTERM caught while it lives: a run checks stop_requested() between chunks of
// steps, checkpoints and returns incomplete. The handlers before it are restored at its end.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  static int caught();  // the signal caught, 0 if none
};

// The scene's config may differ from the one stored in it only in [material], [run] and
// [protocol] (a --config, the command-line overrides). Throws Error if run_dir exists and is not empty, or cannot
// be written.
// One realization: config.run.realizations must be 1 (realizations.hpp runs several). share: a
// realization of an ensemble.
RunResult run_evacuation(const packing::Scene& scene, const config::SceneConfig& config,
                         const std::filesystem::path& scene_path, const std::filesystem::path& run_dir, int threads,
                         const std::optional<RunShare>& share = std::nullopt);
// steps: a later end than the run's (its config's [run] steps), to take a run, stopped or
// finished, further; the result is the run that had been asked for with that end from the start
// (retention.csv the same, bit for bit: a run whose end is off its output schedule loses the
// row and snapshot it wrote there). A run that ended at rest is not taken further.
RunResult resume_evacuation(const std::filesystem::path& run_dir, int threads,
                            std::optional<std::int64_t> steps = std::nullopt,
                            const std::optional<RunShare>& share = std::nullopt);

// A finished run that ended at rest before its end (run.stop_at_rest): a longer run would add nothing.
bool ended_at_rest(const std::filesystem::path& run_dir);

// Throws Error, naming run_dir, unless a run of config can be taken on to steps: a later end, and
// no vibration that lasts to its end.
void check_extension(const std::filesystem::path& run_dir, const config::SceneConfig& config, std::int64_t steps);

// The first line of a run's config.toml: the scene it was made from, as the sweep and the study
// scripts compare it ("# scene: <absolute path>").
std::string scene_line(const std::filesystem::path& scene_path);
// The scene a run directory's config.toml names; "" when it names none (a LIGGGHTS run read back).
std::string scene_of_run(const std::filesystem::path& run_dir);

// Creates run_dir, or checks that it is an empty, writable directory. Throws Error otherwise;
// hint says what to do when it is not empty.
void prepare_run_dir(const std::filesystem::path& run_dir, const std::string& hint);

}  // namespace tpms::evacuation
