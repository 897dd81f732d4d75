// tpms_dem evacuate: a scene's evacuation into a run directory, or a stopped run resumed.
#include <charconv>
#include <cstdio>
#include <cstdlib>

#include "commands.hpp"
#include "common/error.hpp"
#include "common/units.hpp"
#include "config/keys.hpp"
#include "config_options.hpp"
#include "dem/time_step_guard.hpp"
#include "evacuation/evacuation_run.hpp"
#include "evacuation/realizations.hpp"

namespace tpms::cli {
namespace {

int report(const evacuation::RunResult& r) {
  if (!r.complete) return 130;
  if (r.realizations > 1)
    std::printf(
        "final retention: %.3f %% (median of %d realizations, %.3f-%.3f %%)\nrun directory: %s (summary.json, "
        "retention_band.csv, realization_1..%d)\n",
        r.final_retention, r.realizations, r.final_min, r.final_max, r.run_dir.c_str(), r.realizations);
  else
    std::printf("final retention: %.3f %%\nrun directory: %s (summary.json, retention.csv, snapshots.xdmf)\n",
                r.final_retention, r.run_dir.c_str());
  return 0;
}

// The scene's config with the settings, or with the [material], [run] and [protocol] of the
// config file at path, whose [cell] and [bed] must be the scene's: one packed bed, run with
// other physics or settings.
config::SceneConfig run_config(const config::SceneConfig& scene, const std::string& scene_path, const std::string& path,
                               const config::Settings& settings) {
  if (path.empty()) return config::with_run_settings(scene, settings, scene_path);
  config::check_run_settings(settings);
  config::SceneConfig c = config::read_scene_config(path, settings);
  if (c.poured_packing && !scene.poured_packing) {  // the scene holds the φ its bed was poured at
    std::printf("--config %s: its bed is poured; the scene's phi = %.4f is taken as that bed\n", path.c_str(),
                scene.packing_fraction);
    c.packing_fraction = scene.packing_fraction;
    c.poured_packing = false;
  }
  if (!config::same_bed(c, scene))
    throw Error("--config " + path +
                " has a different [cell] or [bed] than the scene (only [material], "
                "[run] and [protocol] may differ)");
  return c;
}

// What the engine refuses at its start and a config alone decides (a time step or a vibration
// it cannot resolve), refused before the scene's particles are read. The engine checks again
// with the bed's smallest sphere.
void check_steps(const config::SceneConfig& c) {
  std::string warning;
  const double r = 0.5 * c.diameter;
  dem::check_time_step(c.run.time_step, c.material, r, warning);
  if (c.protocol.vibrates())
    dem::check_vibration(c.run.time_step, c.material, r, config::resolved_vibration(c), warning);
}

}  // namespace

Command add_evacuate(CLI::App& app, const Context&) {
  struct Options {
    std::string scene, out, resume, config;
    int threads = 0;
    ConfigOptions settings;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("evacuate", "run the evacuation of a scene into a run directory");
  cmd->add_option("--scene", o->scene, "scene file from 'tpms_dem pack'");
  cmd->add_option("--out", o->out, "run directory to create");
  cmd->add_option("--resume", o->resume,
                  "continue a stopped run from its run directory (with --steps N: take a run, also a finished one, "
                  "on to step N)");
  cmd->add_option("--threads", o->threads, "threads (default: all cores)");
  cmd->add_option("--config", o->config,
                  "take [material], [run] and [protocol] from this scene config (same [cell] and [bed])");
  o->settings.add(*cmd, run_key);
  return {cmd, [o] {
            if (o->threads < 0) throw Error("--threads " + std::to_string(o->threads) + " must be >= 0");
            const config::Settings& settings = o->settings.settings();
            if (!o->resume.empty()) {
              if (!o->scene.empty() || !o->out.empty() || !o->config.empty())
                throw Error("--resume takes the run directory alone (no --scene/--out/--config)");
              if (!o->settings.settings_except({"run.steps"}).empty())
                throw Error(
                    "--resume continues the run with its own settings: only --steps (a later end) and "
                    "--threads may be given with it");
              std::optional<std::int64_t> steps;
              // The later end, checked by the key's own range.
              const config::Key& key = *config::find_key("run.steps");
              for (const config::Setting& s : settings) {
                std::int64_t v = 0;
                const auto [end, ec] = std::from_chars(s.value.data(), s.value.data() + s.value.size(), v);
                if (ec != std::errc() || end != s.value.data() + s.value.size() ||
                    !key.range.contains(static_cast<double>(v)))
                  throw Error(s.option + (s.option.rfind("--set ", 0) == 0 ? "=" : " ") + s.value +
                              " is not allowed (allowed: an integer " + key.range.text() + ")");
                steps = v;
              }
              if (evacuation::is_ensemble(o->resume))
                return report(evacuation::resume_realizations(o->resume, o->threads, steps));
              return report(evacuation::resume_evacuation(o->resume, o->threads, steps));
            }
            if (o->scene.empty() || o->out.empty())
              throw Error("evacuate needs --scene and --out (or --resume RUN_DIR)");
            const config::SceneConfig c =
                run_config(packing::scene_file_config(o->scene), o->scene, o->config, settings);
            check_steps(evacuation::realization_config(c, static_cast<int>(c.run.realizations)));  // the longest Δt
            const packing::Scene scene = packing::read_scene(o->scene);
            std::printf(
                "scene %s: %zu trapped, %zu wall particles; wall %s, k_c = %g kJ/m^3 (%s Coulomb cap), %lld steps\n",
                o->scene.c_str(), scene.counts.trapped, scene.counts.wall, config::wall_kind_name(c.run.wall).c_str(),
                kilojoules_per_m3(c.material.cohesion_energy_density),
                dem::coulomb_cap_name(c.material.coulomb_cap).c_str(), static_cast<long long>(c.run.steps));
            if (c.run.realizations > 1)
              return report(evacuation::run_realizations(scene, c, o->scene, o->out, o->threads));
            return report(evacuation::run_evacuation(scene, c, o->scene, o->out, o->threads));
          }};
}

}  // namespace tpms::cli
