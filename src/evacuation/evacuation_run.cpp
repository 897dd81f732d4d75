#include "evacuation/evacuation_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <optional>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "common/output_file.hpp"
#include "evacuation/cell_retention.hpp"
#include "evacuation/diagnostics.hpp"
#include "evacuation/evacuation_setup.hpp"
#include "evacuation/leakage.hpp"
#include "evacuation/progress_bar.hpp"
#include "evacuation/rest_watch.hpp"
#include "evacuation/retention.hpp"
#include "evacuation/scales.hpp"
#include "evacuation/snapshots.hpp"
#include "evacuation/summary.hpp"

namespace tpms::evacuation {
namespace fs = std::filesystem;
namespace {

std::atomic<int> g_stop_signal{0};  // lock-free: set by the handler, read by every realization's thread
static_assert(std::atomic<int>::is_always_lock_free);
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }
using Handler = void (*)(int);
Handler g_old_int = nullptr, g_old_term = nullptr;

// Steps between looks at the clock and the signal flag.
constexpr std::int64_t kChunk = 100;

// What a run carries from one segment to the next besides the engine's checkpoint.
struct Totals {
  double wall_seconds = 0.0;
  double particle_steps = 0.0;
  int segments = 0;
  dem::StepTimes times;  // where the engine's share of wall_seconds went
};

Totals read_totals(const fs::path& path) {
  Totals t;
  std::ifstream in(path);
  if (!(in >> t.wall_seconds >> t.particle_steps >> t.segments >> t.times.integration >> t.times.rebuilds >>
        t.times.forces))
    throw Error("cannot resume: '" + path.string() + "' is missing or damaged");
  return t;
}

class Run {
 public:
  Run(const fs::path& dir, const config::SceneConfig& config, int threads, const std::optional<RunShare>& share)
      : dir_(dir), config_(config), threads_(threads), share_(share), scales_{config.shell.cell_size, dem::kGravity},
        cells_(config.shell.cell_size, config.shell.cells), rest_(rest_watch_for(config)) {}

  RunResult fresh(const packing::Scene& scene, const fs::path& scene_path) {
    write_text_atomically(dir_ / "config.toml", scene_line(scene_path) + "\n" + config::to_toml(config_));
    packing::Scene s = scene;
    s.config = config_;
    c2_ = scene.c2, c3_ = scene.c3;
    leaks_.emplace(share_ ? share_->regions : packing::stored_regions(config_, c2_, c3_), config_.kept_side);
    EvacuationSetup setup =
        share_ ? make_evacuation(s, threads_, share_->walls) : make_evacuation(s, threads_, print_stage);
    sdf_start_contacts_ = setup.sdf_start_contacts;
    wall_description_ = setup.wall_description;
    sim_.emplace(setup.particles, setup.config, setup.walls);
    initial_ = sim_->present_mobile_count();
    const dem::Snapshot start = sim_->snapshot();
    initial_cells_ = cells_.count(start);
    write_wall(dir_, start);
    std::string cells_initial;
    for (std::int64_t n : initial_cells_) cells_initial += " " + std::to_string(n);
    write_text_atomically(dir_ / "run_info.txt", "initial_trapped " + std::to_string(initial_) +
                                                     "\nsdf_start_contacts " + std::to_string(sdf_start_contacts_) +
                                                     "\nlevels " + exact(c2_) + " " + exact(c3_) + "\nwall " +
                                                     wall_description_ + "\ncells_initial" + cells_initial + "\n");
    output();
    return loop();
  }

  // extend: config_ has a later end than the run's config.toml (resume_evacuation checked it).
  RunResult resume(bool extend = false) {
    read_info();
    auto walls = share_ ? share_->walls : make_walls(config_, c2_, c3_, print_stage);
    sim_.emplace(dem::Simulation::restore(dir_ / "checkpoint.bin", walls, threads_));
    totals_ = read_totals(dir_ / "checkpoint.state");
    leaks_.emplace(share_ ? share_->regions : packing::stored_regions(config_, c2_, c3_), config_.kept_side);
    leaks_->load(dir_);
    const std::int64_t at = sim_->step_count();
    // A row off the output schedule before the run's end is the end of a run that has been
    // taken further (--resume with --steps): a run asked for with the later end would not have
    // it, so it is dropped here, its snapshot with it, and the watch never sees it.
    const auto old_end = [&](std::int64_t step) {
      return step % config_.run.output_every != 0 && step < config_.run.steps;
    };
    std::vector<std::int64_t> dropped;
    for (const RetentionRow& r : read_retention(dir_ / "retention.csv")) {
      if (r.step > at) break;
      if (old_end(r.step)) {
        dropped.push_back(r.step);
        continue;
      }
      rows_.push_back(r);
      at_rest_ = rest_.observe(r);
      snapshots_.push_back({r.step, r.time, static_cast<std::size_t>(r.count)});
    }
    if (rows_.empty()) throw Error("cannot resume: '" + (dir_ / "retention.csv").string() + "' has no rows");
    if (initial_cells_.empty()) {
      // A run of an older tpms_dem (one cell, no retention_cells.csv): its one cell is the cube.
      initial_cells_ = {initial_};
      for (const RetentionRow& r : rows_) cell_rows_.push_back({r.step, r.t_norm, {r.count}});
    } else {
      for (CellCountRow& r : read_cell_retention(dir_ / "retention_cells.csv", cells_, initial_cells_))
        if (r.step <= at && !old_end(r.step)) cell_rows_.push_back(std::move(r));
    }
    if (cell_rows_.size() != rows_.size())
      throw Error("cannot resume: '" + (dir_ / "retention_cells.csv").string() + "' and retention.csv differ in rows");
    initial_ = rows_.front().count;
    for (int k = 0; k < static_cast<int>(kPaperTimes.size()); ++k)
      if (paper_step(k) <= at) paper_.push_back(read_paper_time(dir_ / "paper_times", k + 1));
    if (extend) {
      // Taken on to a later end, now that everything is read back: summary.json first, so that
      // a stop between the two leaves a stopped run at its old end.
      fs::remove(dir_ / "summary.json");
      std::ifstream in(dir_ / "config.toml");
      std::string first;
      std::getline(in, first);
      write_text_atomically(dir_ / "config.toml",
                            (first.rfind("#", 0) == 0 ? first + "\n" : "") + config::to_toml(config_));
    }
    // Only now that config.toml holds the later end (which makes the old end's row off the
    // schedule before the end, so a stop from here on drops it again on the next resume).
    if (!dropped.empty()) {
      write_retention(dir_ / "retention.csv", rows_);
      write_cell_retention(dir_ / "retention_cells.csv", cells_, cell_rows_);
      write_snapshot_index(dir_, snapshots_);
      for (const std::int64_t step : dropped) remove_snapshot(dir_, step);
    }
    std::fprintf(stderr, "tpms_dem: resuming %s at step %lld\n", dir_.c_str(), static_cast<long long>(at));
    return loop();
  }

 private:
  std::int64_t paper_step(int k) const { return std::llround(kPaperTimes[k] * scales_.time() / config_.run.time_step); }

  void read_info() {
    std::ifstream in(dir_ / "run_info.txt");
    std::string key;
    in >> key >> initial_ >> key >> sdf_start_contacts_ >> key >> c2_ >> c3_ >> key;
    std::getline(in >> std::ws, wall_description_);
    if (!in) throw Error("cannot resume: '" + (dir_ / "run_info.txt").string() + "' is missing or damaged");
    initial_cells_.clear();
    if (in >> key) {  // absent in runs of an older tpms_dem, which ran one cell
      initial_cells_.assign(static_cast<std::size_t>(cells_.size()), 0);
      for (std::int64_t& n : initial_cells_) in >> n;
    } else if (cells_.size() == 1) {
      return;
    }
    if (!in || key != "cells_initial")
      throw Error("cannot resume: '" + (dir_ / "run_info.txt").string() + "' is missing or damaged");
  }

  void output() {
    const dem::Simulation& s = *sim_;
    const std::int64_t count = s.present_mobile_count();
    rows_.push_back({s.step_count(), s.time(), s.time() / scales_.time(), count,
                     initial_ > 0 ? 100.0 * static_cast<double>(count) / static_cast<double>(initial_) : 0.0,
                     s.kinetic_energy()});
    at_rest_ = rest_.observe(rows_.back());
    write_retention(dir_ / "retention.csv", rows_);
    const dem::Snapshot now = s.snapshot();
    cell_rows_.push_back({s.step_count(), rows_.back().t_norm, cells_.count(now)});
    write_cell_retention(dir_ / "retention_cells.csv", cells_, cell_rows_);
    if (const std::size_t added = leaks_->look(now); added > 0) {
      leaks_->save(dir_);
      std::fprintf(stderr,
                   "\ntpms_dem: warning: %zu more trapped particle(s) reached the far side of the shell by "
                   "t*=%.3f (%zu in all, ids in %s): through a wall too thin or too porous for the "
                   "impacts, or around the wall's end along an open face of the cell\n",
                   added, rows_.back().t_norm, leaks_->ids().size(), (dir_ / "leaked_ids.txt").c_str());
    }
    snapshots_.push_back(write_snapshot(dir_, now, s.step_count(), s.time()));
    write_snapshot_index(dir_, snapshots_);
  }

  // The totals of every segment so far, this one included.
  Totals totals_now() const {
    const dem::StepTimes& t = sim_->step_times();
    Totals now = totals_;
    now.wall_seconds += segment_seconds();
    now.particle_steps += segment_particle_steps_;
    now.segments += 1;
    now.times.integration += t.integration;
    now.times.rebuilds += t.rebuilds;
    now.times.forces += t.forces;
    return now;
  }

  void checkpoint() {
    sim_->save_checkpoint(dir_ / "checkpoint.bin");
    const Totals t = totals_now();
    char buf[200];
    std::snprintf(buf, sizeof buf, "%.17g %.17g %d %.17g %.17g %.17g\n", t.wall_seconds, t.particle_steps, t.segments,
                  t.times.integration, t.times.rebuilds, t.times.forces);
    write_text_atomically(dir_ / "checkpoint.state", buf);
    last_checkpoint_ = std::chrono::steady_clock::now();
  }

  double segment_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  RunResult loop() {
    const std::int64_t total = config_.run.steps, every = config_.run.output_every;
    fs::create_directories(dir_ / "paper_times");
    std::optional<StopSignals> signals;  // an ensemble's realizations share the ensemble's
    if (!share_) signals.emplace();
    start_ = last_checkpoint_ = std::chrono::steady_clock::now();
    std::optional<ProgressBar> bar;
    if (!share_) bar.emplace("evacuate", static_cast<double>(sim_->step_count()) / static_cast<double>(total));
    RunResult result;
    result.run_dir = dir_;
    while (sim_->step_count() < total && !(config_.run.stop_at_rest && at_rest_)) {
      const std::int64_t now = sim_->step_count();
      std::int64_t next = std::min(total, (now / every + 1) * every);
      for (int k = 0; k < static_cast<int>(kPaperTimes.size()); ++k)
        if (paper_step(k) > now) next = std::min(next, paper_step(k));
      next = std::min(next, now + kChunk);
      const double present = static_cast<double>(sim_->present_mobile_count());
      sim_->step(next - now);
      segment_particle_steps_ += present * static_cast<double>(next - now);
      for (int k = 0; k < static_cast<int>(kPaperTimes.size()); ++k)
        if (paper_step(k) == next) {
          const dem::Snapshot particles = sim_->snapshot();
          const std::vector<dem::Contact> contacts = sim_->contacts();
          paper_.push_back(observe_paper_time({particles, contacts, sim_->step_count(), sim_->time()}, k + 1, scales_,
                                              config_.diameter, config_.material.density, dir_ / "paper_times"));
        }
      if (next % every == 0 || next == total) output();
      const double rate = segment_particle_steps_ / std::max(1e-9, segment_seconds());
      char text[160];
      std::snprintf(text, sizeof text, "step %lld/%lld t=%.4f s (t*=%.3f) retention %.2f%% %.3g p-steps/s",
                    static_cast<long long>(next), static_cast<long long>(total), sim_->time(),
                    sim_->time() / scales_.time(), rows_.back().percent, rate);
      const double fraction = static_cast<double>(next) / static_cast<double>(total);
      if (bar) bar->update(fraction, text);
      else share_->progress(fraction, text);
      const bool stop = StopSignals::caught() != 0 || (share_ && share_->cancel && share_->cancel->load());
      if (stop || std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_).count() >=
                      config_.run.checkpoint_every) {
        checkpoint();
      }
      if (stop) {
        if (bar) bar->finish();
        if (share_) return result;  // the ensemble says how to continue
        std::fprintf(stderr,
                     "tpms_dem: stopped by signal %d at step %lld; checkpoint saved, continue with "
                     "'tpms_dem evacuate --resume %s'\n",
                     StopSignals::caught(), static_cast<long long>(sim_->step_count()), dir_.c_str());
        return result;
      }
    }
    if (bar) bar->finish();
    if (sim_->step_count() < total)
      std::fprintf(stderr,
                   "tpms_dem: %sat rest at step %lld (t*=%.3f): no sphere left for t* %.2f and the kinetic "
                   "energy stayed below %g of its peak; the run ends there, retention %.3f%% held to the "
                   "requested t*=%.3f (run.stop_at_rest)\n",
                   share_ ? (dir_.filename().string() + ": ").c_str() : "", static_cast<long long>(sim_->step_count()),
                   rows_.back().t_norm, kRestStretch, dem::kRestEnergyFraction, rows_.back().percent,
                   static_cast<double>(total) * config_.run.time_step / scales_.time());
    checkpoint();
    write_summary();
    result.complete = true;
    result.final_retention = rows_.back().percent;
    return result;
  }

  void write_summary() {
    const Totals t = totals_now();
    RunFacts f;
    f.engine = std::string("tpms_dem ") + TPMS_VERSION;
    f.wall_description = wall_description_;
    f.trapped_initial = initial_;
    f.sdf_start_contacts = sdf_start_contacts_;
    f.leaked_through_wall = leaks_->ids().size();
    f.kernel = sim_->kernel_name();
    f.threads = sim_->threads();
    f.wall_seconds = t.wall_seconds;
    f.particle_steps = t.particle_steps;
    f.segments = t.segments;
    f.times = t.times;
    f.neighbour_rebuilds = sim_->neighbor_rebuilds();
    f.paper = paper_;
    f.cells_initial = initial_cells_;
    f.cells_final = cells_.count(sim_->snapshot());
    evacuation::write_summary(dir_ / "summary.json", config_, rows_.back(), f);
  }

  fs::path dir_;
  config::SceneConfig config_;
  int threads_;
  std::optional<RunShare> share_;
  Scales scales_;
  ArrayCells cells_;
  std::vector<std::int64_t> initial_cells_;  // trapped spheres in each cell at t = 0 (run_info.txt)
  std::vector<CellCountRow> cell_rows_;
  double c2_ = 0.0, c3_ = 0.0;  // the scene's level-set levels (run_info.txt)
  std::optional<LeakWatch> leaks_;
  std::optional<dem::Simulation> sim_;
  std::int64_t initial_ = 0;
  std::size_t sdf_start_contacts_ = 0;
  std::string wall_description_;
  std::vector<RetentionRow> rows_;
  RestWatch rest_;
  bool at_rest_ = false;  // the last row found the run at rest
  std::vector<SnapshotEntry> snapshots_;
  std::vector<PaperTimeRecord> paper_;
  Totals totals_;
  double segment_particle_steps_ = 0.0;
  std::chrono::steady_clock::time_point start_, last_checkpoint_;
};

}  // namespace

StopSignals::StopSignals() {
  g_stop_signal = 0;
  g_old_int = std::signal(SIGINT, on_stop_signal);
  g_old_term = std::signal(SIGTERM, on_stop_signal);
}

StopSignals::~StopSignals() {
  std::signal(SIGINT, g_old_int);
  std::signal(SIGTERM, g_old_term);
}

int StopSignals::caught() { return g_stop_signal.load(); }

namespace {
constexpr const char* kSceneMark = "# scene: ";
}

std::string scene_line(const fs::path& scene_path) { return kSceneMark + fs::absolute(scene_path).string(); }

std::string scene_of_run(const fs::path& run_dir) {
  std::ifstream in(run_dir / "config.toml");
  std::string first;
  std::getline(in, first);
  const std::string mark = kSceneMark;
  return first.rfind(mark, 0) == 0 ? first.substr(mark.size()) : "";
}

void prepare_run_dir(const fs::path& dir, const std::string& hint) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw Error("run directory '" + dir.string() + "' is a file");
    if (!fs::is_empty(dir, ec))
      throw Error("run directory '" + dir.string() + "' exists and is not empty (" + hint + ")");
    check_writable(dir / "config.toml");
    return;
  }
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create run directory '" + dir.string() + "': " + ec.message());
}

RunResult run_evacuation(const packing::Scene& scene, const config::SceneConfig& config, const fs::path& scene_path,
                         const fs::path& run_dir, int threads, const std::optional<RunShare>& share) {
  if (config.run.realizations != 1)
    throw Error("run.realizations = " + std::to_string(config.run.realizations) +
                ": an ensemble runs with run_realizations (evacuation/realizations.hpp)");
  config::validate(config);
  prepare_run_dir(run_dir, "choose another --out, or continue it with --resume");
  try {
    return Run(run_dir, config, threads, share).fresh(scene, scene_path);
  } catch (...) {
    // A run that failed before its first checkpoint leaves nothing behind.
    std::error_code ec;
    if (!fs::exists(run_dir / "checkpoint.bin", ec)) fs::remove_all(run_dir, ec);
    throw;
  }
}

void check_extension(const fs::path& run_dir, const config::SceneConfig& config, std::int64_t steps) {
  if (steps <= config.run.steps)
    throw Error("--steps " + std::to_string(steps) + " is not beyond the run's end, step " +
                std::to_string(config.run.steps) + " (--resume with --steps takes a run further)");
  // A vibration that lasts to the run's end would stop at the old end, not the new one.
  if (config.protocol.vibrates() && config::resolved_vibration(config).stop >=
                                        static_cast<double>(config.run.steps) * config.run.time_step * (1.0 - 1e-12))
    throw Error("cannot take '" + run_dir.string() +
                "' further: its vibration lasts to its end, and would stop "
                "there instead of at the new end");
}

bool ended_at_rest(const fs::path& run_dir) {
  if (!fs::exists(run_dir / "summary.json")) return false;
  const config::SceneConfig config = config::read_scene_config(run_dir / "config.toml");
  const std::vector<RetentionRow> rows = read_retention(run_dir / "retention.csv");
  return rows.empty() || rows.back().step < config.run.steps;
}

RunResult resume_evacuation(const fs::path& run_dir, int threads, std::optional<std::int64_t> steps,
                            const std::optional<RunShare>& share) {
  if (!fs::exists(run_dir / "checkpoint.bin"))
    throw Error("cannot resume '" + run_dir.string() +
                "': no checkpoint.bin in it (not a run directory, or "
                "stopped before its first checkpoint)");
  config::SceneConfig config = config::read_scene_config(run_dir / "config.toml");
  const bool finished = fs::exists(run_dir / "summary.json");
  if (finished && !steps)
    throw Error("cannot resume '" + run_dir.string() +
                "': the run is complete (summary.json exists; --steps N beyond " + std::to_string(config.run.steps) +
                " takes it further)");
  if (steps) {
    check_extension(run_dir, config, *steps);
    if (ended_at_rest(run_dir))
      throw Error("cannot take '" + run_dir.string() +
                  "' further: it ended at rest (run.stop_at_rest), so nothing "
                  "more would happen");
    config.run.steps = *steps;  // config.toml is rewritten once the run is restored (Run::resume)
  }
  return Run(run_dir, config, threads, share).resume(steps.has_value());
}

}  // namespace tpms::evacuation
