// tpms_dem rest-check: for runs made to their end (--stop-at-rest false), where the rest rule
// would have ended each, what it would have held, and what the run still lost after that point.
#include <cstdio>

#include "commands.hpp"
#include "common/error.hpp"
#include "evacuation/rest_watch.hpp"
#include "evacuation/retention.hpp"

namespace fs = std::filesystem;

namespace tpms::cli {
namespace {

int rest_check(const std::vector<std::string>& dirs) {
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
