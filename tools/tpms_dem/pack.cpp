// tpms_dem pack: a scene config (TOML) → a packed and carved bed (a scene file, HDF5).
#include <cmath>
#include <cstdio>

#include "commands.hpp"
#include "common/error.hpp"
#include "common/number_list.hpp"
#include "common/output_file.hpp"
#include "config_options.hpp"
#include "evacuation/progress_bar.hpp"

namespace tpms::cli {

packing::Scene pack_scene(const config::SceneConfig& poured_or_not, const std::string& provenance) {
  config::check_bed_size(poured_or_not);  // before a pour (its φ is below 0.62's)
  const config::SceneConfig config =
      with_poured_packing(poured_or_not, poured_or_not.material.cohesion_energy_density, poured_or_not.seed, 0);
  evacuation::ProgressBar bar("pack");
  packing::Scene scene =
      packing::make_scene(config, provenance, [&](const std::string& stage, double f) { bar.update(f, stage); });
  bar.finish();
  std::printf("cell: %s\n", surface::describe(config.shell).c_str());
  const packing::BedStats& b = scene.bed;
  std::printf(
      "bed: %zu spheres, phi = %.4f, mean coordination %.2f, %.3f contacts a sphere of mean overlap %.4f%% of d_p, "
      "deepest overlap %.4f%% of the smaller diameter, %d relaxation steps, %.1f s\n",
      b.count, b.packing_fraction, b.mean_coordination, b.contacts_per_sphere, 100.0 * b.mean_overlap,
      100.0 * b.deepest_overlap, b.iterations, b.seconds);
  if (config.relax == config::BedRelax::ContactLaw)
    std::printf("relaxed with the contact law: %lld steps (%.4g s)%s\n", static_cast<long long>(b.relax_steps),
                static_cast<double>(b.relax_steps) * config.run.time_step,
                config.relax_time > 0.0 ? ", its velocities kept" : ", to rest");
  if (config.relax == config::BedRelax::Gravity)
    std::printf("settled under gravity (up %s): %lld steps (%.4g s) with the contact law, to rest, cut to the box\n",
                config::direction_text(config.protocol.up).c_str(), static_cast<long long>(b.relax_steps),
                static_cast<double>(b.relax_steps) * config.run.time_step);
  if (config.sizes) {
    const config::SizeDistribution& d = *config.sizes;
    std::vector<double> drawn;
    for (const double r : scene.radius) drawn.push_back(2.0 * r);
    const auto q = [&](double f) { return 1e6 * config::volume_quantile(drawn, f); };
    if (d.is_table())
      std::printf("sizes: a table of %zu sizes by volume, %.4g-%.4g um", d.sizes().size(), 1e6 * d.d_min(),
                  1e6 * d.d_max());
    else
      std::printf(
          "sizes: log-normal by volume fitted to D10/D50/D90 = %.4g/%.4g/%.4g um (mu = ln %.4g um, sigma = %.4f), "
          "truncated to %.4g-%.4g um",
          1e6 * d.d10(), 1e6 * d.d50(), 1e6 * d.d90(), 1e6 * std::exp(d.mu()), d.sigma(), 1e6 * d.d_min(),
          1e6 * d.d_max());
    std::printf("; d_p = %.4g um (its volume median); the scene's spheres: D10/D50/D90 = %.4g/%.4g/%.4g um by volume\n",
                1e6 * config.diameter, q(0.1), q(0.5), q(0.9));
  }
  const packing::CarveCounts& n = scene.counts;
  const std::string side = config.shell.part ? "outside the part" : "side " + config::side_name(config.kept_side);
  std::printf("carved: %zu trapped (%s), %zu wall, %zu wall dropped (out of reach), %zu deleted\n", n.trapped,
              side.c_str(), n.wall, n.wall_dropped, n.deleted);
  return scene;
}

config::SceneConfig with_stl_part(config::SceneConfig c, const std::string& stl, const config::Settings& settings) {
  for (const config::Setting& s : settings)
    if (s.key == "cell.cells" || s.key == "cell.periodic")
      throw Error(s.option + " applies to TPMS arrays, not to a part (--stl)");
  c.shell.part = surface::load_part(stl);
  const double length = c.shell.part->box.size().maxCoeff();
  c = config::at_size(c, length / c.diameter);  // the run keeps its end in t*
  c.shell.cell_size = length;
  c.shell.cells = {1, 1, 1};
  c.shell.calibration.reset();
  return c;
}

Command add_pack(CLI::App& app, const Context& ctx) {
  struct Options {
    std::string config, out, stl, seeds;
    ConfigOptions settings;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("pack", "pack and carve a bed: scene config (TOML) -> scene file (HDF5)");
  cmd->add_option("--config", o->config, "scene config, e.g. data/scenes/default.toml")->required();
  cmd->add_option("--out", o->out, "scene file to write")->required();
  cmd->add_option("--stl", o->stl,
                  "a part (binary or ASCII STL, mm) instead of the config's [cell]: its wall thickness the "
                  "config's, L its box's longest edge");
  cmd->add_option("--seeds", o->seeds,
                  "comma-separated bed seeds: packing realizations, one scene each, OUT's name with _seed<s> "
                  "before its extension (scene.h5 -> scene_seed1.h5, ...)");
  o->settings.add(*cmd, [](const config::Key& k) {
    return k.path() == "bed.seed" || k.path() == "cell.cells" || k.path() == "cell.periodic";
  });
  return {cmd, [o, prov = ctx.provenance] {
            config::SceneConfig c = config::read_scene_config(o->config, o->settings.settings());
            if (!o->stl.empty()) c = with_stl_part(c, o->stl, o->settings.settings());
            std::vector<std::pair<std::string, config::SceneConfig>> scenes;
            if (o->seeds.empty()) {
              scenes.emplace_back(o->out, c);
            } else {
              for (const config::Setting& s : o->settings.settings())
                if (s.key == "bed.seed") throw Error("--seeds and " + s.option + " both give the bed's seed");
              const std::filesystem::path out(o->out);
              for (const std::int64_t v :
                   integer_list(o->seeds, "--seeds list", {.noun = "a seed (an integer >= 0)", .distinct = true})) {
                c.seed = static_cast<std::uint64_t>(v);
                const std::filesystem::path name =
                    out.parent_path() / (out.stem().string() + "_seed" + std::to_string(v) + out.extension().string());
                scenes.emplace_back(name.string(), c);
              }
            }
            for (const auto& [path, config] : scenes) check_writable(path);  // every name before the first bed
            for (const auto& [path, config] : scenes) {
              packing::write_scene(path, pack_scene(config, prov));
              std::printf("wrote %s\n", path.c_str());
            }
            return 0;
          }};
}

}  // namespace tpms::cli
