#include "evacuation/realizations.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iterator>
#include <mutex>
#include <thread>

#include <omp.h>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/hdf5_file.hpp"
#include "common/number_text.hpp"
#include "common/output_file.hpp"
#include "evacuation/evacuation_setup.hpp"
#include "evacuation/progress_bar.hpp"
#include "evacuation/retention_band.hpp"
#include "evacuation/scales.hpp"

namespace tpms::evacuation {
namespace fs = std::filesystem;
namespace {

// realizations.txt: what the ensemble's realizations share besides config.toml.
struct EnsembleInfo {
  int realizations = 0;
  double c2 = 0.0, c3 = 0.0;  // the scene's level-set levels, for the walls
  Engine engine = Engine::TpmsDem;
};

EnsembleInfo read_info(const fs::path& dir) {
  EnsembleInfo info;
  std::ifstream in(dir / "realizations.txt");
  std::string key, perturbation, engine;
  double step = 0.0;
  in >> key >> info.realizations >> key >> info.c2 >> info.c3 >> key >> perturbation >> step;
  if (!in || info.realizations < 2 || perturbation != "time_step" || step != kRealizationStep)
    throw Error("cannot resume: '" + (dir / "realizations.txt").string() + "' is missing or damaged");
  if (!(in >> key >> engine)) engine = "tpms_dem";  // written before ensembles of LIGGGHTS runs
  if (engine != "tpms_dem" && engine != "liggghts")
    throw Error("cannot resume: '" + (dir / "realizations.txt").string() + "' names the engine '" + engine +
                "' (allowed: tpms_dem or liggghts)");
  info.engine = engine == "liggghts" ? Engine::Liggghts : Engine::TpmsDem;
  return info;
}

fs::path scene_of(const fs::path& dir) {
  const std::string scene = scene_of_run(dir);
  if (scene.empty()) throw Error("cannot resume: '" + (dir / "config.toml").string() + "' does not name its scene");
  return scene;
}

// What to do with each realization of an ensemble.
enum class Todo { Done, Resume, Extend, Start };

// Runs the realizations' todos, at most min(count, threads) at once, one progress bar for all.
class Ensemble {
 public:
  Ensemble(fs::path dir, const config::SceneConfig& config, int threads, RunShare share)
      : dir_(std::move(dir)), config_(config), share_(std::move(share)) {
    const int n = static_cast<int>(config.run.realizations);
    total_threads_ = threads > 0 ? threads : omp_get_max_threads();  // as one run counts them
    share_.cancel = cancel_;
    fraction_.assign(static_cast<std::size_t>(n), 0.0);
    results_.resize(static_cast<std::size_t>(n));
  }

  // todo[i] for realization i + 1; scene: for those to start (nullptr when none is).
  RunResult run(const std::vector<Todo>& todo, const packing::Scene* scene) {
    std::vector<int> work;
    for (int i = 0; i < static_cast<int>(todo.size()); ++i) {
      if (todo[i] == Todo::Done) {
        fraction_[i] = 1.0, ++done_;
        continue;
      }
      work.push_back(i);
      if (todo[i] != Todo::Start) {  // the part done before, for the ETA
        const std::vector<RetentionRow> rows = read_retention(realization_dir(dir_, i + 1) / "retention.csv");
        if (!rows.empty())
          fraction_[i] = static_cast<double>(rows.back().step) / static_cast<double>(config_.run.steps);
      }
    }
    int at_once = std::max(1, std::min(static_cast<int>(work.size()), total_threads_));
    if (at_once > 1 && !hdf5_thread_safe()) {
      std::fprintf(stderr, "tpms_dem: this HDF5 library is not a thread-safe build: one realization at a time\n");
      at_once = 1;
    }
    const int each = std::max(1, total_threads_ / at_once);
    std::fprintf(stderr, "tpms_dem: %d realizations (%zu to run), %d at once on %d thread(s) each\n",
                 static_cast<int>(todo.size()), work.size(), at_once, each);
    StopSignals signals;
    bar_.emplace("evacuate", mean_fraction());
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex error_mutex;
    std::vector<std::thread> workers;
    for (int w = 0; w < at_once; ++w)
      workers.emplace_back([&] {
        for (;;) {
          if (StopSignals::caught() != 0) return;
          {
            std::lock_guard<std::mutex> lock(error_mutex);
            if (error) return;
          }
          const std::size_t k = next++;
          if (k >= work.size()) return;
          const int i = work[k];
          try {
            results_[i] = run_one(i, todo[i], scene, each);
          } catch (...) {
            std::lock_guard<std::mutex> lock(error_mutex);
            if (!error) {
              try {
                throw;
              } catch (const Error& e) {  // named, so the user knows which one to look at
                error = std::make_exception_ptr(Error("realization " + std::to_string(i + 1) + ": " + e.what()));
              } catch (...) {
                error = std::current_exception();
              }
            }
            cancel_->store(true);  // the others checkpoint and stop
            return;
          }
        }
      });
    for (std::thread& t : workers) t.join();
    bar_->finish();
    if (error) {
      bool checkpointed = false;
      for (int i = 1; i <= static_cast<int>(todo.size()); ++i)
        checkpointed = checkpointed || fs::exists(realization_dir(dir_, i) / "checkpoint.bin");
      try {
        std::rethrow_exception(error);
      } catch (const Error& e) {  // one line, with how to go on where there is something to go on from
        if (!checkpointed) throw;
        throw Error(std::string(e.what()) + "; the others are checkpointed: 'tpms_dem evacuate --resume " +
                    dir_.string() + "' continues once the cause is fixed");
      }
    }
    RunResult result;
    result.run_dir = dir_;
    result.realizations = static_cast<int>(todo.size());
    for (int i : work)
      if (!results_[i].complete) {
        std::fprintf(stderr,
                     "tpms_dem: stopped by signal %d; checkpoints saved, continue with 'tpms_dem evacuate --resume "
                     "%s'\n",
                     StopSignals::caught(), dir_.c_str());
        return result;
      }
    return finish_realizations(dir_, config_, total_threads_);
  }

 private:
  RunResult run_one(int i, Todo todo, const packing::Scene* scene, int threads) {
    const fs::path dir = realization_dir(dir_, i + 1);
    RunShare share = share_;
    share.progress = [this, i](double fraction, const std::string& text) { report(i, fraction, text); };
    RunResult r;
    if (todo == Todo::Start) {
      std::error_code ec;
      fs::remove_all(dir, ec);  // a realization stopped before its first checkpoint starts again
      r = run_evacuation(*scene, realization_config(config_, i + 1), scene_of(dir_), dir, threads, share);
    } else {
      r = resume_evacuation(dir, threads, todo == Todo::Extend ? std::optional(config_.run.steps) : std::nullopt,
                            share);
    }
    if (r.complete) report(i, 1.0, "finished");
    return r;
  }

  double mean_fraction() const {
    double sum = 0.0;
    for (double f : fraction_) sum += f;
    return sum / static_cast<double>(fraction_.size());
  }

  void report(int i, double fraction, const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    fraction_[i] = fraction;
    if (fraction >= 1.0 && text == "finished") ++done_;
    bar_->update(mean_fraction(), std::to_string(done_) + "/" + std::to_string(fraction_.size()) +
                                      " done; realization " + std::to_string(i + 1) + ": " + text);
  }

  fs::path dir_;
  config::SceneConfig config_;
  RunShare share_;
  int total_threads_ = 1;
  std::shared_ptr<std::atomic<bool>> cancel_ = std::make_shared<std::atomic<bool>>(false);
  std::mutex mutex_;
  std::vector<double> fraction_;
  int done_ = 0;
  std::optional<ProgressBar> bar_;
  std::vector<RunResult> results_;
};

}  // namespace

RunResult finish_realizations(const fs::path& run_dir, const config::SceneConfig& config, int threads) {
  const int n = static_cast<int>(config.run.realizations);
  std::vector<std::vector<RetentionRow>> curves;
  std::vector<double> finals;
  std::vector<std::int64_t> leaked;
  double wall_seconds = 0.0, particle_steps = 0.0;
  bool all_at_rest = true;
  nlohmann::ordered_json first;
  for (int i = 1; i <= n; ++i) {
    const fs::path dir = realization_dir(run_dir, i);
    curves.push_back(read_retention(dir / "retention.csv"));
    std::ifstream in(dir / "summary.json");
    const nlohmann::ordered_json s = nlohmann::ordered_json::parse(in, nullptr, false);
    try {
      finals.push_back(s.at("final_retention_percent").get<double>());
      leaked.push_back(s.at("leaked_through_wall").get<std::int64_t>());
      const double seconds = s.at("wall_time_s").get<double>();
      wall_seconds += seconds;
      particle_steps += s.at("particle_steps_per_s").get<double>() * seconds;
      all_at_rest = all_at_rest && s.at("stopped_at_rest").get<bool>();
    } catch (const nlohmann::json::exception&) {
      throw Error("'" + (dir / "summary.json").string() + "' is missing or damaged");
    }
    if (i == 1) first = s;
  }
  const std::vector<BandRow> band = retention_band(curves);
  write_retention_band(run_dir / "retention_band.csv", band);
  std::vector<double> sorted = finals;
  std::sort(sorted.begin(), sorted.end());
  nlohmann::ordered_json j = first;
  j["realizations"] = n;
  j["realization_perturbation"] =
      "time step (1 + (i - 1) " + exact(kRealizationStep) + "), i = 1.." + std::to_string(n);
  j["final_retention_percent"] = quantile(sorted, 0.5);
  j["final_retention_band_percent"] = {{"median", quantile(sorted, 0.5)},
                                       {"q1", quantile(sorted, 0.25)},
                                       {"q3", quantile(sorted, 0.75)},
                                       {"min", sorted.front()},
                                       {"max", sorted.back()}};
  j["realization_final_retention_percent"] = finals;
  double t_end = 0.0;
  for (const std::vector<RetentionRow>& c : curves) t_end = std::max(t_end, c.back().t_norm);
  j["t_norm_end"] = t_end;
  j["stopped_at_rest"] = all_at_rest;
  j["steps"] = config.run.steps;
  j["t_norm_requested_end"] = static_cast<double>(config.run.steps) * config.run.time_step /
                              Scales{config.shell.cell_size, dem::kGravity}.time();
  std::int64_t leaked_total = 0;
  for (const std::int64_t n : leaked) leaked_total += n;
  j["leaked_through_wall"] = leaked_total;
  j["realization_leaked_through_wall"] = leaked;
  // What is one realization's, not the ensemble's, is left to the realizations' own summaries:
  // the final and per-cell counts, the paper-time records, how the run went.
  for (const char* key : {"trapped_final", "cell_retention", "paper_times_t_norm", "peak_speed_norm", "segments",
                          "seconds_in", "neighbour_rebuilds"})
    j.erase(key);
  j["threads"] = threads;
  j["wall_time_s"] = wall_seconds;  // the realizations' together (they may run at once)
  j["particle_steps_per_s"] = particle_steps / std::max(1e-9, wall_seconds);
  write_text_atomically(run_dir / "summary.json", j.dump(2) + "\n");
  RunResult result;
  result.run_dir = run_dir;
  result.realizations = n;
  result.complete = true;
  result.final_retention = quantile(sorted, 0.5);
  result.final_min = sorted.front();
  result.final_max = sorted.back();
  return result;
}

void write_ensemble_files(const fs::path& run_dir, const std::string& source, const config::SceneConfig& config,
                          double c2, double c3, Engine engine) {
  write_text_atomically(run_dir / "config.toml", source + "\n" + config::to_toml(config));
  write_text_atomically(run_dir / "realizations.txt",
                        "realizations " + std::to_string(config.run.realizations) + "\nlevels " + exact(c2) + " " +
                            exact(c3) + "\nperturbation time_step " + exact(kRealizationStep) + "\nengine " +
                            (engine == Engine::Liggghts ? "liggghts" : "tpms_dem") + "\n");
}

config::SceneConfig realization_config(const config::SceneConfig& config, int i) {
  config::SceneConfig c = config;
  c.run.realizations = 1;
  c.run.time_step = config.run.time_step * (1.0 + static_cast<double>(i - 1) * kRealizationStep);
  return c;
}

fs::path realization_dir(const fs::path& run_dir, int i) { return run_dir / ("realization_" + std::to_string(i)); }

bool is_ensemble(const fs::path& run_dir) { return fs::exists(run_dir / "realizations.txt"); }

bool resumable(const fs::path& run_dir) {
  if (fs::exists(run_dir / "summary.json")) return false;
  if (!is_ensemble(run_dir)) return fs::exists(run_dir / "checkpoint.bin");
  std::ifstream in(run_dir / "realizations.txt");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.find("engine liggghts") == std::string::npos;  // LIGGGHTS runs go on in LIGGGHTS
}

RunResult run_realizations(const packing::Scene& scene, const config::SceneConfig& config, const fs::path& scene_path,
                           const fs::path& run_dir, int threads) {
  if (config.run.realizations < 2)
    throw Error("run.realizations = " + std::to_string(config.run.realizations) + ": one run is run_evacuation's");
  config::validate(config);
  prepare_run_dir(run_dir, "choose another --out, or continue it with --resume");
  try {
    write_ensemble_files(run_dir, scene_line(scene_path), config, scene.c2, scene.c3, Engine::TpmsDem);
    std::fprintf(stderr, "tpms_dem: %lld realizations, time steps %s (1 + (i - 1) %s)\n",
                 static_cast<long long>(config.run.realizations), exact(config.run.time_step).c_str(),
                 exact(kRealizationStep).c_str());
    RunShare share{make_walls(config, scene.c2, scene.c3, print_stage),
                   packing::stored_regions(config, scene.c2, scene.c3),
                   {},
                   {}};
    Ensemble e(run_dir, config, threads, share);
    return e.run(std::vector<Todo>(static_cast<std::size_t>(config.run.realizations), Todo::Start), &scene);
  } catch (...) {
    // An ensemble none of whose realizations reached a checkpoint leaves nothing behind.
    std::error_code ec;
    bool any = false;
    for (int i = 1; i <= config.run.realizations; ++i)
      any = any || fs::exists(realization_dir(run_dir, i) / "checkpoint.bin", ec);
    if (!any) fs::remove_all(run_dir, ec);
    throw;
  }
}

RunResult resume_realizations(const fs::path& run_dir, int threads, std::optional<std::int64_t> steps) {
  const EnsembleInfo info = read_info(run_dir);
  if (info.engine == Engine::Liggghts)
    throw Error("cannot resume '" + run_dir.string() +
                "': its realizations are LIGGGHTS runs read back by import-run (run the case's run.sh "
                "on, then import-run it again)");
  config::SceneConfig config = config::read_scene_config(run_dir / "config.toml");
  if (config.run.realizations != info.realizations)
    throw Error("cannot resume '" + run_dir.string() + "': its config.toml and realizations.txt differ in N");
  const bool finished = fs::exists(run_dir / "summary.json");
  if (finished && !steps)
    throw Error("cannot resume '" + run_dir.string() +
                "': the ensemble is complete (summary.json exists; --steps N beyond " +
                std::to_string(config.run.steps) + " takes it further)");
  if (steps) {
    check_extension(run_dir, config, *steps);
    // The ensemble's end first: a stop from here on leaves realizations to take on to it.
    std::error_code ec;
    fs::remove(run_dir / "summary.json", ec);
    fs::remove(run_dir / "retention_band.csv", ec);
    config.run.steps = *steps;
    write_text_atomically(run_dir / "config.toml", scene_line(scene_of(run_dir)) + "\n" + config::to_toml(config));
  }
  std::vector<Todo> todo;
  bool start = false;
  for (int i = 1; i <= info.realizations; ++i) {
    const fs::path dir = realization_dir(run_dir, i);
    Todo t = Todo::Start;
    if (fs::exists(dir / "checkpoint.bin")) {
      const std::int64_t end = config::read_scene_config(dir / "config.toml").run.steps;
      if (end > config.run.steps)  // taken further alone: its band would run past the others'
        throw Error("cannot resume '" + run_dir.string() + "': realization " + std::to_string(i) + " ends at step " +
                    std::to_string(end) + ", beyond the ensemble's " + std::to_string(config.run.steps) +
                    " (take the ensemble itself further: --resume " + run_dir.string() + " --steps " +
                    std::to_string(end) + ")");
      if (end < config.run.steps)
        t = ended_at_rest(dir) ? Todo::Done : Todo::Extend;  // at rest, it holds its retention
      else t = fs::exists(dir / "summary.json") ? Todo::Done : Todo::Resume;
    }
    start = start || t == Todo::Start;
    todo.push_back(t);
  }
  std::optional<packing::Scene> scene;
  if (start) scene.emplace(packing::read_scene(scene_of(run_dir)));
  RunShare share{
      make_walls(config, info.c2, info.c3, print_stage), packing::stored_regions(config, info.c2, info.c3), {}, {}};
  std::fprintf(stderr, "tpms_dem: resuming the ensemble %s\n", run_dir.c_str());
  return Ensemble(run_dir, config, threads, share).run(todo, scene ? &*scene : nullptr);
}

}  // namespace tpms::evacuation
