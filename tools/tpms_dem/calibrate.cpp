// tpms_dem calibrate: k_c from an angle of repose. The fixed-base heap test at every k_c and
// seed (PHYSICS.md §8), the table of angles, the CSV, and, given a measured angle, the k_c
// that matches it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "calibration/heap_test.hpp"
#include "calibration/kc_match.hpp"
#include "commands.hpp"
#include "common/error.hpp"
#include "common/number_list.hpp"
#include "common/number_text.hpp"
#include "common/output_file.hpp"
#include "common/units.hpp"
#include "config_options.hpp"
#include "evacuation/progress_bar.hpp"

namespace tpms::cli {
namespace {

int calibrate(const std::string& config_path, const config::Settings& settings, const std::string& kcs,
              const std::string& seeds, std::optional<double> angle, const calibration::HeapTestOptions& o,
              const std::string& out, int threads) {
  const config::SceneConfig c = config::read_scene_config(config_path, settings);
  std::vector<double> kc_values = number_list(kcs, "--kc list", {.noun = "a cohesion energy density >= 0 (kJ/m^3)"});
  std::sort(kc_values.begin(), kc_values.end());
  if (kc_values.empty() || std::adjacent_find(kc_values.begin(), kc_values.end()) != kc_values.end())
    throw Error("--kc list '" + kcs + "' must name each k_c once");
  std::vector<std::uint64_t> seed_values;
  for (const std::int64_t v : integer_list(seeds, "--seeds list", {.noun = "a seed (an integer >= 0)"}))
    seed_values.push_back(static_cast<std::uint64_t>(v));
  if (angle && !(*angle > 0.0 && *angle < 90.0))
    throw Error("--angle " + exact(*angle) + " deg is not allowed (allowed: 0 < angle < 90)");
  if (angle && kc_values.size() < 2) throw Error("--angle needs at least two k_c values in --kc to match it");
  if (std::filesystem::exists(out)) throw Error("'" + out + "' exists: give a new file for --out");
  std::printf("heap test (PHYSICS.md §8): base radius %g d_p, column %g base radii high, material and bed of %s\n",
              o.base_radius_dp, o.column_height, config_path.c_str());
  std::printf("kc_kJ_per_m3 seed angle_deg apex_over_d heap_spheres column_spheres t_end_s at_rest stands wall_s\n");
  std::string csv =
      "kc_kJ_per_m3,seed,angle_deg,apex_over_d,heap_spheres,column_spheres,t_end_s,at_rest,stands,wall_s\n";
  std::vector<calibration::AngleAtKc> curve;
  for (const double kc : kc_values) {
    calibration::AngleAtKc at{joules_per_m3(kc), {}};
    for (const std::uint64_t seed : seed_values) {
      evacuation::ProgressBar bar("heap k_c " + exact(kc) + " seed " + std::to_string(seed));
      const calibration::HeapTestResult r = calibration::run_heap_test(
          c, joules_per_m3(kc), seed, o, threads,
          [&](double t, double end) { bar.update(t / end, "t = " + exact(std::round(t * 1e4) / 1e4) + " s"); });
      bar.finish();
      char row[256];
      std::snprintf(row, sizeof row, "%g,%llu,%.4f,%.4f,%zu,%zu,%.4f,%s,%s,%.1f", kc,
                    static_cast<unsigned long long>(seed), r.angle.degrees, r.angle.apex / c.diameter, r.angle.spheres,
                    r.column, r.time, r.at_rest ? "true" : "false", r.stands ? "true" : "false", r.seconds);
      csv += std::string(row) + "\n";
      std::string line = row;
      std::replace(line.begin(), line.end(), ',', ' ');
      std::printf("%s%s%s\n", line.c_str(),
                  r.stands ? "   (the column stands: cohesion holds a steep face, reported as 90 deg)" : "",
                  r.at_rest ? "" : "   (not at rest by the end: the angle is that of a moving heap)");
      std::fflush(stdout);
      at.degrees.push_back(r.angle.degrees);
    }
    curve.push_back(at);
  }
  write_text_atomically(out, csv);
  std::printf("\nk_c (kJ/m^3)  angle of repose (deg), mean +- sd over %zu packing(s)\n", seed_values.size());
  for (const calibration::AngleAtKc& a : curve)
    std::printf("%12g  %.2f +- %.2f\n", kilojoules_per_m3(a.kc), a.mean(), a.sd());
  std::printf("wrote %s\n", out.c_str());
  if (angle) {
    const calibration::KcMatch m = calibration::match_kc(curve, *angle);
    const auto kj = [](const std::optional<double>& v) {
      return v ? exact(std::round(kilojoules_per_m3(*v) * 100) / 100) : std::string("beyond the range");
    };
    std::printf("measured angle %g deg: k_c = %.2f kJ/m^3 (mean curve; %s to %s kJ/m^3 from mean +- sd)\n", *angle,
                kilojoules_per_m3(m.kc), kj(m.kc_low).c_str(), kj(m.kc_high).c_str());
  }
  return 0;
}

}  // namespace

Command add_calibrate(CLI::App& app, const Context&) {
  struct Options {
    std::string config = default_scene(), out = "repose.csv", kcs = "0,10,20,35,45", seeds = "1,2,3";
    std::optional<double> angle;
    calibration::HeapTestOptions heap;
    int threads = 0;
    ConfigOptions settings;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "k_c from an angle of repose: the fixed-base heap test over k_c and packings (PHYSICS.md §8)");
  cmd->add_option("--config", o->config, "scene config whose [material], [bed] and [run] time step the heaps use")
      ->capture_default_str();
  cmd->add_option("--kc", o->kcs, "comma-separated k_c list (kJ/m^3)")->capture_default_str();
  cmd->add_option("--seeds", o->seeds, "comma-separated packing seeds (the spread is the uncertainty)")
      ->capture_default_str();
  cmd->add_option("--angle", o->angle, "a measured angle of repose (deg): print the k_c that matches it");
  cmd->add_option("--base-radius", o->heap.base_radius_dp, "base radius in d_p")->capture_default_str();
  cmd->add_option("--column-height", o->heap.column_height, "column height in base radii")->capture_default_str();
  cmd->add_option("--out", o->out, "CSV file to write (one row per heap)")->capture_default_str();
  cmd->add_option("--threads", o->threads, "threads (default: all cores)");
  o->settings.add(*cmd, [](const config::Key&) { return false; });
  return {cmd, [o] {
            if (o->threads < 0) throw Error("--threads " + std::to_string(o->threads) + " must be >= 0");
            return calibrate(o->config, o->settings.settings(), o->kcs, o->seeds, o->angle, o->heap, o->out,
                             o->threads);
          }};
}

}  // namespace tpms::cli
