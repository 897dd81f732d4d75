// tpms_dem rest-check: for runs made to their end (--stop-at-rest false), where the rest rule
// would have ended each, what it would have held, and what the run still lost after that point.
// An ensemble (PHYSICS.md §11) is checked realization by realization, then as a band: the median
// and range of what its realizations lost after rest.
#include <algorithm>
#include <cstdio>
#include <tuple>

#include "commands.hpp"
#include "common/error.hpp"
#include "evacuation/realizations.hpp"
#include "evacuation/rest_watch.hpp"
#include "evacuation/retention.hpp"
#include "evacuation/retention_band.hpp"

namespace fs = std::filesystem;

namespace tpms::cli {
namespace {

// The run directories to check: an ensemble's realizations in its place, and for each ensemble
// the range [first, end) of its realizations in that list.
struct Runs {
  std::vector<std::string> dirs;
  std::vector<std::tuple<std::string, std::size_t, std::size_t>> ensembles;
};

Runs expand(const std::vector<std::string>& given) {
  Runs r;
  for (const std::string& d : given) {
    if (!evacuation::is_ensemble(d)) {
      r.dirs.push_back(d);
      continue;
    }
    const std::size_t first = r.dirs.size();
    const int n = static_cast<int>(config::read_scene_config(fs::path(d) / "config.toml").run.realizations);
    for (int i = 1; i <= n; ++i) r.dirs.push_back(evacuation::realization_dir(d, i).string());
    r.ensembles.emplace_back(d, first, r.dirs.size());
  }
  return r;
}

int rest_check(const std::vector<std::string>& given) {
  const Runs runs = expand(given);
  const std::vector<std::string>& dirs = runs.dirs;
  // Every run is read before anything is printed, so a bad one gives only its error.
  std::vector<std::pair<std::vector<evacuation::RetentionRow>, std::size_t>> checked;
  for (const std::string& d : dirs) {
    std::vector<evacuation::RetentionRow> rows = evacuation::read_retention(fs::path(d) / "retention.csv");
    if (rows.empty()) throw Error("'" + d + "/retention.csv' has no rows");
    const config::SceneConfig c = config::read_scene_config(fs::path(d) / "config.toml");
    const std::size_t k = evacuation::first_rest_row(rows, evacuation::rest_watch_for(c));
    checked.emplace_back(std::move(rows), k);
  }
  std::printf("run rest_t_norm retention_at_rest_percent final_percent lost_after_pp steps_saved_percent\n");
  for (std::size_t n = 0; n < dirs.size(); ++n) {
    const auto& [rows, k] = checked[n];
    const char* d = dirs[n].c_str();
    const evacuation::RetentionRow& last = rows.back();
    if (k == rows.size()) {
      std::printf("%s never at rest (to t*=%.3f, %.4f %%)\n", d, last.t_norm, last.percent);
      continue;
    }
    const evacuation::RetentionRow& r = rows[k];
    std::printf("%s %.3f %.4f %.4f %.4f %.1f\n", d, r.t_norm, r.percent, last.percent, r.percent - last.percent,
                100.0 * (1.0 - static_cast<double>(r.step) / static_cast<double>(last.step)));
  }
  for (const auto& [d, first, end] : runs.ensembles) {
    std::vector<double> lost;
    for (std::size_t n = first; n < end; ++n) {
      const auto& [rows, k] = checked[n];
      if (k < rows.size()) lost.push_back(rows[k].percent - rows.back().percent);
    }
    std::sort(lost.begin(), lost.end());
    if (lost.empty()) {
      std::printf("%s: none of its %zu realizations at rest\n", d.c_str(), end - first);
      continue;
    }
    std::printf("%s: %zu of %zu realizations at rest; lost after rest: median %.4f, range %.4f-%.4f points\n",
                d.c_str(), lost.size(), end - first, evacuation::quantile(lost, 0.5), lost.front(), lost.back());
  }
  return 0;
}

}  // namespace

Command add_rest_check(CLI::App& app, const Context&) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand(
      "rest-check",
      "for runs made to the end: where the stop-at-rest rule would have ended them, and what they lost after");
  cmd->add_option("run_dirs", *dirs, "run directories")->required();
  return {cmd, [dirs] { return rest_check(*dirs); }};
}

}  // namespace tpms::cli
