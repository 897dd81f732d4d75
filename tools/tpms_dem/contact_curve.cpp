// tpms_dem contact-curve: the cohesive pair's equilibrium against k_c (PHYSICS.md §2 check).
#include <cstdio>

#include "commands.hpp"
#include "common/number_list.hpp"
#include "common/units.hpp"
#include "evacuation/contact_curve.hpp"

namespace tpms::cli {

Command add_contact_curve(CLI::App& app, const Context&) {
  struct Options {
    std::string kcs = "10,20,25,30,35,37,38,39,40,45", config;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("contact-curve", "PHYSICS.md §2 check: equilibrium overlap and force against k_c");
  cmd->add_option("--kc", o->kcs, "comma-separated k_c list (kJ/m^3)")->capture_default_str();
  cmd->add_option("--config", o->config, "take the material from this scene config (default: the paper's)");
  return {cmd, [o] {
            const config::SceneConfig c =
                o->config.empty() ? config::SceneConfig{} : config::read_scene_config(o->config);
            // An equilibrium needs cohesion: k_c > 0.
            const std::vector<double> kcs =
                number_list(o->kcs, "--kc list", {.noun = "a cohesion energy density > 0 (kJ/m^3)", .min_open = true});
            std::printf("kc_kJ_per_m3 overlap_over_d force_over_weight\n");
            for (const double v : kcs) {
              dem::Material m = c.material;
              m.cohesion_energy_density = joules_per_m3(v);
              dem::validate(m);
              const evacuation::ContactCurvePoint p = evacuation::settle_cohesive_pair(m, c.diameter);
              std::printf("%g %.6e %.4f\n", v, p.overlap_over_d, p.force_over_weight);
            }
            return 0;
          }};
}

}  // namespace tpms::cli
