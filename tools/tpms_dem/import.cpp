// tpms_dem import: a LIGGGHTS data file (atom_style granular) as a scene file; import-run: a
// LIGGGHTS run of an exported case as a run directory.
#include <algorithm>
#include <cstdio>

#include "commands.hpp"
#include "common/error.hpp"
#include "common/number_list.hpp"
#include "common/output_file.hpp"
#include "liggghts/import.hpp"
#include "liggghts/run_import.hpp"

namespace tpms::cli {
namespace {

// A list of atom types "1,2" (an integer from 1 to 1 000 000 each); may be empty.
std::vector<int> atom_types(const std::string& list, const std::string& option) {
  std::vector<int> types;
  for (const std::int64_t t : integer_list(
           list, option, {.noun = "an atom type (an integer >= 1)", .min = 1.0, .max = 1000000.0, .non_empty = false}))
    types.push_back(static_cast<int>(t));
  return types;
}

std::string type_set(const liggghts::ImportedScene& in, bool frozen) {
  std::vector<int> seen;
  for (std::size_t i = 0; i < in.data.particles.size(); ++i)
    if (in.data.particles[i].frozen == frozen && std::find(seen.begin(), seen.end(), in.data.type[i]) == seen.end())
      seen.push_back(in.data.type[i]);
  std::sort(seen.begin(), seen.end());
  std::string s;
  for (int t : seen) s += (s.empty() ? "" : ",") + std::to_string(t);
  return s.empty() ? "none" : s;
}
int import(const std::string& file, const std::string& out, const std::string& frozen, const std::string& mobile,
           const std::string& units, const std::string& config_path, const std::string& prov) {
  liggghts::LiggghtsImportOptions o;
  o.frozen_types = atom_types(frozen, "--frozen-types");
  o.mobile_types = atom_types(mobile, "--mobile-types");
  try {
    o.units = liggghts::parse_lammps_units(units);
  } catch (const Error& e) {
    throw Error(std::string("--units: ") + e.what());
  }
  if (!config_path.empty()) o.config = config::read_scene_config(config_path);
  check_writable(out);
  const liggghts::ImportedScene in = liggghts::import_liggghts(file, o, prov);
  const packing::Scene& s = in.scene;
  const config::SceneConfig& c = s.config;
  std::printf("read %s (units %s): %zu atoms, %zu trapped (types %s), %zu wall (types %s)%s\n", file.c_str(),
              units.c_str(), in.data.particles.size(), s.counts.trapped, type_set(in, false).c_str(), s.counts.wall,
              type_set(in, true).c_str(), s.v.empty() ? "" : ", trapped spheres moving");
  std::printf("cell: %s (the data file's box), d_p = %.6g um; %s\n", surface::describe(c.shell).c_str(),
              1e6 * c.diameter,
              o.config ? ("material and run from " + config_path).c_str()
                       : "the study's defaults (paper material, Schwarz-P, 4 d_p level-set shell, side A, "
                         "t/sqrt(2L/g) = 8.25 in 50 outputs)");
  std::printf("spheres: volume fraction %.4f of the box, mean coordination %.2f, deepest overlap %.4f%% of d_p\n",
              s.bed.packing_fraction, s.bed.mean_coordination, 100.0 * s.bed.deepest_overlap);
  if (in.frozen_with_velocity > 0)
    std::printf("note: %zu wall atoms have a velocity in the file; wall particles are at rest here\n",
                in.frozen_with_velocity);
  packing::write_scene(out, s);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace

Command add_import(CLI::App& app, const Context& ctx) {
  struct Options {
    std::string data_file, out, frozen_types = "1", mobile_types, units = "si", config;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("import", "read a LIGGGHTS data file (atom_style granular) as a scene file");
  cmd->add_option("--liggghts", o->data_file, "the LIGGGHTS data file")->required();
  cmd->add_option("--out", o->out, "scene file to write")->required();
  cmd->add_option("--frozen-types", o->frozen_types, "comma-separated atom types of the frozen wall particles")
      ->capture_default_str();
  cmd->add_option("--mobile-types", o->mobile_types,
                  "comma-separated atom types of the trapped powder (default: all others)");
  cmd->add_option("--units", o->units, "the file's LIGGGHTS units: si or micro")->capture_default_str();
  cmd->add_option("--config", o->config,
                  "scene config for the material, shell and run (default: the study's, the cell from the box)");
  return {cmd, [o, prov = ctx.provenance] {
            return import(o->data_file, o->out, o->frozen_types, o->mobile_types, o->units, o->config, prov);
          }};
}

Command add_import_run(CLI::App& app, const Context&) {
  struct Options {
    std::string case_dir, out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("import-run", "read a LIGGGHTS run of an exported case as a run directory");
  cmd->add_option("--liggghts", o->case_dir, "the case directory (export --liggghts), after ./run.sh")->required();
  cmd->add_option("--out", o->out, "run directory to create")->required();
  return {cmd, [o] {
            const liggghts::RunImport r = liggghts::import_liggghts_run(o->case_dir, o->out);
            if (r.realizations > 1 && !r.complete)
              std::printf("read %s: %d realizations, LIGGGHTS on %d process%s, the shortest to step %lld\n",
                          o->case_dir.c_str(), r.realizations, r.processes, r.processes == 1 ? "" : "es",
                          static_cast<long long>(r.last_step));
            else
              std::printf("read %s (LIGGGHTS on %d process%s): %zu outputs to step %lld, retention %.4f%%%s\n",
                          o->case_dir.c_str(), r.processes, r.processes == 1 ? "" : "es", r.outputs,
                          static_cast<long long>(r.last_step), r.final_retention,
                          r.realizations > 1
                              ? (" (the median of " + std::to_string(r.realizations) + " realizations)").c_str()
                              : "");
            if (!r.complete)
              std::printf("note: the run%s stopped before the case's last step; %s has no summary.json\n",
                          r.realizations > 1 ? " of a realization" : "", o->out.c_str());
            std::printf("wrote %s\n", o->out.c_str());
            return 0;
          }};
}

}  // namespace tpms::cli
