#pragma once
// N realizations of one scene (PHYSICS.md §11): runs that differ only by round-off, realization i
// (1..N) with the time step Δt (1 + (i − 1)·10⁻⁷), so that the first is the run the config asks
// for, bit for bit. The run directory holds
//   config.toml          the config as asked (run.realizations = N)
//   realizations.txt     N, the scene's levels and the perturbation: what marks an ensemble
//   realization_<i>/     a run directory each (evacuation_run.hpp), its config.toml with its Δt
//   retention_band.csv   once all are finished (retention_band.hpp)
//   summary.json         once all are finished: the first realization's, with the final retention
//                        the median, and the band and each realization's final retention beside it
// At most min(N, threads) realizations run at once, sharing one scene, one wall and the threads;
// a realization gives the same bits on any number of threads. A stopped ensemble continues with
// resume_realizations: finished realizations are kept, stopped ones resumed, the rest started.
#include <cstdint>
#include <filesystem>
#include <optional>

#include "evacuation/evacuation_run.hpp"

namespace tpms::evacuation {

constexpr double kRealizationStep = 1e-7;  // the relative time-step difference of neighbours

// Realization i's config (1 <= i <= config.run.realizations): one run, its Δt perturbed.
config::SceneConfig realization_config(const config::SceneConfig& config, int i);

std::filesystem::path realization_dir(const std::filesystem::path& run_dir, int i);

// Whether run_dir is an ensemble's (it holds realizations.txt).
bool is_ensemble(const std::filesystem::path& run_dir);

// Whether `evacuate --resume run_dir` continues it: a run's checkpoint, or an ensemble of this
// engine's runs, that has not finished (no summary.json).
bool resumable(const std::filesystem::path& run_dir);

// config.run.realizations >= 2. Throws Error as run_evacuation does.
RunResult run_realizations(const packing::Scene& scene, const config::SceneConfig& config,
                           const std::filesystem::path& scene_path, const std::filesystem::path& run_dir, int threads);

// What runs an ensemble's realizations: this engine, or LIGGGHTS (`import-run` of an exported
// ensemble), whose ensemble `evacuate --resume` does not continue.
enum class Engine { TpmsDem, Liggghts };

// An ensemble's own files besides its realizations: config.toml (naming its scene, or the LIGGGHTS
// case it was read from) and realizations.txt (N, the scene's levels c2, c3, the perturbation, the
// engine).
void write_ensemble_files(const std::filesystem::path& run_dir, const std::string& source,
                          const config::SceneConfig& config, double c2, double c3, Engine engine);

// retention_band.csv and summary.json of an ensemble whose realizations have all finished
// (each its summary.json); threads: what ran them, for the summary.
RunResult finish_realizations(const std::filesystem::path& run_dir, const config::SceneConfig& config, int threads);

// steps: a later end for every realization that did not end at rest (those hold their retention,
// as they would in the longer run).
RunResult resume_realizations(const std::filesystem::path& run_dir, int threads,
                              std::optional<std::int64_t> steps = std::nullopt);

}  // namespace tpms::evacuation
