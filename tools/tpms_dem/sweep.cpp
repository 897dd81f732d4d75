// tpms_dem sweep: types × cell sizes × k_c as independent runs in parallel (sweep/sweep.hpp).
#include <algorithm>
#include <cstdio>
#include <thread>

#include "commands.hpp"
#include "common/error.hpp"
#include "common/number_list.hpp"
#include "common/output_file.hpp"
#include "common/units.hpp"
#include "config_options.hpp"
#include "sweep/sweep.hpp"

namespace tpms::cli {

Command add_sweep(CLI::App& app, const Context& ctx) {
  struct Options {
    std::string config, out, types = "schwarz_p,gyroid", kcs = "0,35", sizes, seeds;
    int jobs = 0;
    bool fit_shell = false;
    ConfigOptions settings;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("sweep", "types x cell sizes x k_c, independent runs in parallel (finished ones reused)");
  cmd->add_option("--config", o->config, "scene config the runs share")->required();
  cmd->add_option("--types", o->types, "comma-separated types")->capture_default_str();
  cmd->add_option("--kc", o->kcs, "comma-separated k_c list (kJ/m^3)")->capture_default_str();
  cmd->add_option("--out", o->out, "directory for the scenes and run directories")->required();
  cmd->add_option("--jobs", o->jobs, "runs at once (default: the core count)");
  cmd->add_option("--sizes", o->sizes,
                  "comma-separated cell edges in particle diameters, e.g. 20,30,50 (default: the "
                  "config's; steps and outputs scaled to the same t*)");
  cmd->add_option("--seeds", o->seeds,
                  "comma-separated bed seeds: packing realizations of every point, a scene and a run each "
                  "(default: the config's seed; sweep_band.csv gives each point's band)");
  cmd->add_flag("--fit-shell", o->fit_shell,
                "where a size's thickest allowed shell (L/6) is thinner than the config's, use it (default: refuse)");
  o->settings.add(*cmd, [](const config::Key& k) { return run_key_but_kc(k) || k.path() == "cell.cells"; });
  return {
      cmd, [o, ctx] {
        sweep::Request r;
        r.base = config::read_scene_config(o->config, o->settings.settings());  // a bad setting fails here
        if (r.base.shell.part)
          throw Error("--config " + o->config +
                      " is a part (cell.stl): sweep varies TPMS types and cell sizes "
                      "(run pack and evacuate for a part)");
        r.kcs = number_list(o->kcs, "--kc list", {.noun = "a cohesion energy density >= 0 (kJ/m^3)"});
        std::sort(r.kcs.begin(), r.kcs.end());
        if (std::adjacent_find(r.kcs.begin(), r.kcs.end()) != r.kcs.end())
          throw Error("--kc list '" + o->kcs + "' gives a k_c twice");
        if (!o->seeds.empty()) {
          for (const config::Setting& s : o->settings.settings())
            if (s.key == "bed.seed") throw Error("--seeds and " + s.option + " both give the bed's seed");
          for (const std::int64_t v :
               integer_list(o->seeds, "--seeds list", {.noun = "a seed (an integer >= 0)", .distinct = true}))
            r.seeds.push_back(static_cast<std::uint64_t>(v));
          if (r.base.poured_packing && r.seeds.size() > 1)
            throw Error("--seeds list '" + o->seeds +
                        "' has several seeds, and a poured bed (bed.packing_fraction = \"poured\") is poured "
                        "once per sweep (allowed: one seed with a poured bed)");
        }
        if (r.seeds.size() == 1) r.base.seed = r.seeds.front();  // also the seed a poured bed is poured from
        if (r.base.poured_packing) {  // poured once, at the runs' k_c, for every type and size
          if (r.kcs.size() != 1)
            throw Error("--kc list '" + o->kcs +
                        "' has several k_c, and a sweep's runs of one type and size share one bed: a poured "
                        "bed (bed.packing_fraction = \"poured\") is poured at one k_c (allowed: one k_c per sweep)");
          r.base = with_poured_packing(r.base, joules_per_m3(r.kcs.front()), r.base.seed, 0);
        }
        for (const std::string& t : split_list(o->types)) {
          const surface::TpmsType type = surface::parse_type(t);
          if (std::find(r.types.begin(), r.types.end(), type) != r.types.end())
            throw Error("--types list '" + o->types + "' gives " + std::string(surface::type_name(type)) + " twice");
          r.types.push_back(type);
        }
        if (!o->sizes.empty())
          r.sizes_dp = number_list(
              o->sizes, "--sizes list",
              {.noun = "a cell edge in particle diameters (a number > 0)", .min_open = true, .distinct = true});
        r.fit_shell = o->fit_shell;
        r.out = o->out;
        const sweep::Plan plan = sweep::plan(r);
        for (const std::string& note : plan.notes) std::printf("%s\n", note.c_str());
        std::filesystem::create_directories(o->out);
        check_writable(std::filesystem::path(o->out) / "sweep.csv");
        for (const auto& [path, c] : plan.to_pack) packing::write_scene(path, pack_scene(c, ctx.provenance));
        sweep::prepare(plan);
        const int jobs = o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        std::printf("sweep: %zu runs, %d at a time\n", plan.jobs.size(), jobs);
        for (const sweep::Job& j : plan.jobs)
          if (j.done) std::printf("reused %s (finished)\n", j.run.c_str());
        const int failures = sweep::run(plan.jobs, jobs, ctx.self, [](const sweep::Job& j) {
          std::printf("%s %s (k_c = %g)\n", j.resume ? "resumed" : "started", j.run.c_str(), j.kc);
          std::fflush(stdout);
        });
        sweep::write_tables(o->out, plan.jobs);
        std::printf("wrote %s and sweep_band.csv\n", (std::filesystem::path(o->out) / "sweep.csv").c_str());
        return failures == 0 ? 0 : 1;
      }};
}

}  // namespace tpms::cli
