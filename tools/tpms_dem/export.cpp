// tpms_dem export --liggghts: a scene as a LIGGGHTS case (data file, in.evacuate, run.sh).
#include <cstdio>

#include "commands.hpp"
#include "common/error.hpp"
#include "config_options.hpp"
#include "liggghts/export.hpp"

namespace tpms::cli {

Command add_export(CLI::App& app, const Context&) {
  struct Options {
    std::string scene, out;
    bool liggghts = false;
    ConfigOptions settings;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("export", "write a scene as a LIGGGHTS case");
  cmd->add_flag("--liggghts", o->liggghts, "a LIGGGHTS 3.8.0 data file and in.evacuate script")->required();
  cmd->add_option("--scene", o->scene, "scene file")->required();
  cmd->add_option("--out", o->out, "directory to write into")->required();
  o->settings.add(*cmd, run_key);
  return {cmd, [o] {
            const packing::Scene scene = packing::read_scene(o->scene);
            const config::SceneConfig config =
                config::with_run_settings(scene.config, o->settings.settings(), o->scene);
            liggghts::check_exportable(config);
            std::error_code ec;
            std::filesystem::create_directories(o->out, ec);
            if (ec) throw Error("cannot create '" + o->out + "': " + ec.message());
            liggghts::export_liggghts(scene, config, o->out);
            const char* out = o->out.c_str();
            if (config.run.realizations > 1) {
              std::printf(
                  "wrote %lld cases, %s/realization_1..%lld (run them all: %s/run.sh [NP], JOBS at once; read back "
                  "as one ensemble: tpms_dem import-run --liggghts %s --out RUN_DIR)\n",
                  static_cast<long long>(config.run.realizations), out, static_cast<long long>(config.run.realizations),
                  out, out);
              return 0;
            }
            std::printf(
                "wrote %s/data.liggghts and %s/in.evacuate (run: %s/run.sh [NP]; read back: tpms_dem import-run "
                "--liggghts %s --out RUN_DIR)\n",
                out, out, out, out);
            return 0;
          }};
}

}  // namespace tpms::cli
