#pragma once
// A sweep: types × cell sizes × k_c (× packing seeds) of one config, each run its own tpms_dem process
// (`evacuate --config` with the run's whole config, written beside it), as many at once as
// asked. What is already in the output directory is reused where it is what this sweep would
// make: a scene file of the same [cell] and [bed], a finished run (summary.json), or a stopped
// one (resumed from its checkpoint) of the same scene and config (run.checkpoint_every aside);
// anything else is refused. The study scripts (tools/study_run.sh) follow the same rule.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/scene_config.hpp"
#include "surface/tpms_type.hpp"

namespace tpms::sweep {

struct Request {
  config::SceneConfig base;              // the config, with its settings applied
  std::vector<surface::TpmsType> types;  // each once
  std::vector<double> sizes_dp;          // cell edges in d_p; empty: the config's
  std::vector<double> kcs;               // kJ/m³, each once
  std::vector<std::uint64_t> seeds;      // packing realizations, each once; empty: the config's seed
  bool fit_shell = false;                // a shell thicker than a size allows (L/6) becomes L/6
  std::filesystem::path out;
};

struct Job {
  std::string scene, run, type;
  double size_dp = 0.0, kc = 0.0;
  std::optional<std::uint64_t> seed;  // a --seeds sweep's bed seed
  config::SceneConfig config;         // as the run reads it back from <run>.toml
  bool done = false;                  // finished: reused
  bool resume = false;                // stopped with a checkpoint (or an unfinished ensemble): resumed
};

struct Plan {
  std::vector<std::pair<std::string, config::SceneConfig>> to_pack;  // scene files to make
  std::vector<Job> jobs;                                             // sizes × types × seeds × k_c, in that order
  std::vector<std::string> notes;                                    // one line each, for the user (a fitted shell)
};

// The plan for a request against what out already holds; throws Error on a conflict.
Plan plan(const Request& request);

// Makes the run directories ready: a run of this sweep that died before its first checkpoint
// (config.toml of this scene, no checkpoint.bin, not an ensemble) is removed; each new run's <run>.toml
// written.
void prepare(const Plan& plan);

// Runs the jobs that are not done, `at_once` at a time, each as `self evacuate --threads 1 ...`
// with its log in <run>.log; started(job) is called as each starts. Returns the failures.
int run(const std::vector<Job>& jobs, int at_once, const std::string& self,
        const std::function<void(const Job&)>& started);

// sweep.csv: type, size, k_c, seed, run directory and final retention (NaN for an unfinished
// run), an ensemble's realizations and range (PHYSICS.md §11). sweep_band.csv: per type, size and
// k_c the band of every draw there (each seed's run, each realization of an ensemble): their
// number, median, quartiles, lowest and highest final retention.
void write_tables(const std::filesystem::path& out, const std::vector<Job>& jobs);

// A run directory's config.toml and the scene it names, as `evacuate` wrote them.
std::pair<std::string, config::SceneConfig> run_config(const std::filesystem::path& run);

}  // namespace tpms::sweep
