// tpms_dem: pack a bed and carve it with a TPMS shell (a scene), run the evacuation, sweep
// types × cohesion, export a scene to LIGGGHTS, import a LIGGGHTS data file as a scene or a
// LIGGGHTS run as a run directory, and check the cohesive contact law.
#include <CLI/CLI.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "cli_main.hpp"
#include "common/error.hpp"
#include "common/number_text.hpp"
#include "common/output_file.hpp"
#include "common/units.hpp"
#include "calibration/heap_test.hpp"
#include "calibration/kc_match.hpp"
#include "evacuation/contact_curve.hpp"
#include "evacuation/evacuation_run.hpp"
#include "liggghts/export.hpp"
#include "evacuation/progress_bar.hpp"
#include "evacuation/rest_watch.hpp"
#include "evacuation/retention.hpp"
#include "dem/simulation_config.hpp"
#include "evacuation/scales.hpp"
#include "liggghts/import.hpp"
#include "liggghts/run_import.hpp"
#include "packing/openings.hpp"
#include "packing/scene.hpp"

namespace fs = std::filesystem;
using namespace tpms;

namespace {

// The environment that libgomp and glibc read when they are loaded, before main, so the
// program sets it and starts itself again, once:
// - waiting OpenMP threads spin only briefly (10 000 rounds) before they sleep. libgomp's
//   default spins up to 300 000 rounds at every barrier, which stalls a 2-thread run whenever
//   anything else wants a core: the default scene beside a 2-thread run went 1.3e6 p-steps/s
//   with the default and 7.3e6 with this (2026-12-13). A wait policy the user set
//   (OMP_WAIT_POLICY or GOMP_SPINCOUNT) is kept as it is.
// - large allocations ask for transparent huge pages (glibc.malloc.hugetlb=1, where the
//   kernel's THP setting is "madvise", Debian's default): at the study's scale the particle
//   and pair arrays span hundreds of MB, and with 4 KB pages the hardware prefetchers stop
//   at every page boundary (the full-scale scene's force kernel 7 % faster, docs/BENCHMARKS.md).
//   A GLIBC_TUNABLES that already names glibc.malloc.hugetlb is kept.
void set_runtime_environment(char** argv) {
  bool changed = false;
  if (std::getenv("OMP_WAIT_POLICY") == nullptr && std::getenv("GOMP_SPINCOUNT") == nullptr) {
    ::setenv("GOMP_SPINCOUNT", "10000", 1);
    changed = true;
  }
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables == nullptr || std::strstr(tunables, "glibc.malloc.hugetlb") == nullptr) {
    const std::string value =
        tunables == nullptr || *tunables == '\0' ? "glibc.malloc.hugetlb=1"
                                                 : std::string(tunables) + ":glibc.malloc.hugetlb=1";
    ::setenv("GLIBC_TUNABLES", value.c_str(), 1);
    changed = true;
  }
  if (changed) ::execv("/proc/self/exe", argv);  // returns only if it failed: then run as started
}

std::string command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

std::string provenance(int argc, char** argv) {
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return std::string("tpms_dem ") + TPMS_VERSION + ", " + date + ", " + command_line(argc, argv);
}

// Command-line overrides of a config's [run], cohesion, Coulomb cap and [protocol].
struct Overrides {
  std::optional<double> kc;  // kJ/m³
  std::optional<std::string> coulomb_cap;
  std::optional<long long> steps, output_every;
  std::optional<std::string> wall;
  std::optional<double> checkpoint_every;
  std::optional<bool> stop_at_rest;
  std::optional<std::string> up, vibration_direction, vibration_amplitude;
  std::optional<double> vibration_frequency, vibration_peak_acceleration, vibration_start, vibration_stop,
      vibration_sweep_to;
  std::optional<double> rotation_rate;
  std::optional<std::string> rotation_axis, tilt_axis, tilt;
  bool any() const {
    return kc || coulomb_cap || steps || output_every || wall || checkpoint_every || stop_at_rest || up ||
           vibration_direction || vibration_amplitude || vibration_frequency || vibration_peak_acceleration ||
           vibration_start || vibration_stop || vibration_sweep_to || rotation_rate || rotation_axis || tilt_axis ||
           tilt;
  }
  // with_kc false: the command has a k_c list of its own (sweep).
  void add(CLI::App& cmd, bool with_kc = true) {
    if (with_kc) cmd.add_option("--kc", kc, "cohesion energy density k_c (kJ/m^3), e.g. 35");
    cmd.add_option("--coulomb-cap", coulomb_cap,
                   "what the friction cap mu|F_n| takes as F_n with cohesion: repulsive (Hertz + damping, "
                   "LIGGGHTS 3.4-3.8 default) or net (also the SJKR force, LIGGGHTS <= 3.3.1)");
    cmd.add_option("--steps", steps, "steps to run");
    cmd.add_option("--output-every", output_every, "steps between outputs");
    cmd.add_option("--wall", wall, "particles (frozen wall particles) or sdf (the meshed shell)");
    cmd.add_option("--checkpoint-every", checkpoint_every, "wall-clock seconds between checkpoints");
    cmd.add_option("--stop-at-rest", stop_at_rest,
                   "true (default) or false: end the run once no sphere has left for t* 0.5 and the kinetic "
                   "energy stays below 1e-4 of its peak");
    cmd.add_option("--up", up, "the part's direction that points up, e.g. [111] or [0,1,1] (default [001])");
    cmd.add_option("--vibration-frequency", vibration_frequency, "vibrate the part at this frequency (Hz)");
    cmd.add_option("--vibration-amplitude", vibration_amplitude, "vibration amplitude, e.g. 50um");
    cmd.add_option("--vibration-peak-acceleration", vibration_peak_acceleration,
                   "vibration peak acceleration in g (instead of the amplitude)");
    cmd.add_option("--vibration-direction", vibration_direction, "vibration direction, e.g. [001] (default: up)");
    cmd.add_option("--vibration-start", vibration_start, "vibration start (s, default 0)");
    cmd.add_option("--vibration-stop", vibration_stop, "vibration stop (s, default the run's end)");
    cmd.add_option("--vibration-sweep-to", vibration_sweep_to,
                   "sweep the frequency linearly to this value (Hz) at the stop");
    cmd.add_option("--rotation-rate", rotation_rate, "spin the part at this rate (rpm) about --rotation-axis");
    cmd.add_option("--rotation-axis", rotation_axis, "the spin axis, fixed in the part, e.g. [001] (default: up)");
    cmd.add_option("--tilt-axis", tilt_axis, "the tilt axis, fixed in the station, e.g. [100] (default [100])");
    cmd.add_option("--tilt", tilt,
                   "tilt schedule \"time:degrees,...\" (s, degrees), smooth ramps between keys, e.g. "
                   "\"0.02:90,0.06:90,0.08:0\"");
  }
  packing::SceneConfig apply(packing::SceneConfig c) const {
    if (kc) c.material.cohesion_energy_density = joules_per_m3(*kc);
    if (coulomb_cap) {
      try {
        c.material.coulomb_cap = dem::parse_coulomb_cap(*coulomb_cap);
      } catch (const Error& e) {
        throw Error(std::string("--coulomb-cap: ") + e.what());
      }
    }
    if (steps) c.run.steps = *steps;
    if (output_every) c.run.output_every = *output_every;
    if (wall) c.run.wall = packing::parse_wall_kind(*wall);
    if (checkpoint_every) c.run.checkpoint_every = *checkpoint_every;
    if (stop_at_rest) c.run.stop_at_rest = *stop_at_rest;
    packing::Protocol& p = c.protocol;
    if (up) p.up = packing::parse_direction(*up, "--up");
    if (vibration_amplitude && vibration_peak_acceleration)
      throw Error("give one of --vibration-amplitude and --vibration-peak-acceleration, not both");
    if (vibration_frequency) {
      if (!(*vibration_frequency > 0.0))
        throw Error("--vibration-frequency " + exact(*vibration_frequency) + " Hz is not allowed (allowed: > 0)");
      p.frequency = *vibration_frequency;
    }
    if (vibration_amplitude) p.amplitude = parse_length(*vibration_amplitude, "--vibration-amplitude"), p.peak_acceleration = 0.0;
    if (vibration_peak_acceleration) p.peak_acceleration = *vibration_peak_acceleration, p.amplitude = 0.0;
    if (vibration_direction) p.direction = packing::parse_direction(*vibration_direction, "--vibration-direction");
    if (vibration_start) p.start = *vibration_start;
    if (vibration_stop) {
      if (!(*vibration_stop > 0.0))
        throw Error("--vibration-stop " + exact(*vibration_stop) + " s is not allowed (allowed: > the start)");
      p.stop = *vibration_stop;
    }
    if (vibration_sweep_to) {
      if (!(*vibration_sweep_to > 0.0))
        throw Error("--vibration-sweep-to " + exact(*vibration_sweep_to) + " Hz is not allowed (allowed: > 0)");
      p.sweep_to = *vibration_sweep_to;
    }
    if (!p.vibrates() && (vibration_amplitude || vibration_peak_acceleration || vibration_direction ||
                          vibration_start || vibration_stop || vibration_sweep_to))
      throw Error("the vibration options need --vibration-frequency (or protocol.vibration_frequency in the config)");
    if (rotation_rate) {
      if (!std::isfinite(*rotation_rate))
        throw Error("--rotation-rate " + exact(*rotation_rate) + " rpm is not allowed (allowed: a finite number)");
      p.rotation_rate = *rotation_rate;
    }
    if (rotation_axis) p.rotation_axis = packing::parse_direction(*rotation_axis, "--rotation-axis");
    if (tilt_axis) p.tilt_axis = packing::parse_direction(*tilt_axis, "--tilt-axis");
    if (tilt) p.tilt = packing::parse_tilt(*tilt, "--tilt");
    if (!p.rotates() && (rotation_axis || tilt_axis))
      throw Error("--rotation-axis and --tilt-axis need --rotation-rate or --tilt (or protocol.rotation_rate or "
                  "protocol.tilt in the config)");
    packing::validate(c);
    return c;
  }
};

// The config at another cell edge L' = size_dp · d_p: the same shell thickness, and steps and
// outputs scaled by √(L'/L), so the run ends and outputs at the same t* = t/√(2L/g).
packing::SceneConfig at_size(packing::SceneConfig c, double size_dp) {
  const double ratio = size_dp * c.diameter / c.shell.cell_size;
  c.shell.cell_size = size_dp * c.diameter;
  c.run.steps = std::max<std::int64_t>(1, std::llround(static_cast<double>(c.run.steps) * std::sqrt(ratio)));
  c.run.output_every =
      std::max<std::int64_t>(1, std::llround(static_cast<double>(c.run.output_every) * std::sqrt(ratio)));
  return c;
}

packing::Scene pack(const packing::SceneConfig& config, const std::string& prov) {
  evacuation::ProgressBar bar("pack");
  packing::Scene scene = packing::make_scene(config, prov, [&](const std::string& stage, double f) {
    bar.update(f, stage);
  });
  bar.finish();
  std::printf("cell: %s\n", surface::describe(config.shell).c_str());
  const packing::BedStats& b = scene.bed;
  std::printf("bed: %zu spheres, phi = %.4f, mean coordination %.2f, deepest overlap %.4f%% of the smaller "
              "diameter, %d relaxation steps, %.1f s\n",
              b.count, b.packing_fraction, b.mean_coordination, 100.0 * b.deepest_overlap, b.iterations, b.seconds);
  if (config.sizes) {
    const packing::SizeDistribution& d = *config.sizes;
    std::vector<double> drawn;
    for (const double r : scene.radius) drawn.push_back(2.0 * r);
    const auto q = [&](double f) { return 1e6 * packing::volume_quantile(drawn, f); };
    if (d.is_table())
      std::printf("sizes: a table of %zu sizes by volume, %.4g-%.4g um", d.sizes().size(), 1e6 * d.d_min(), 1e6 * d.d_max());
    else
      std::printf("sizes: log-normal by volume fitted to D10/D50/D90 = %.4g/%.4g/%.4g um (mu = ln %.4g um, sigma = %.4f), "
                  "truncated to %.4g-%.4g um",
                  1e6 * d.d10(), 1e6 * d.d50(), 1e6 * d.d90(), 1e6 * std::exp(d.mu()), d.sigma(), 1e6 * d.d_min(),
                  1e6 * d.d_max());
    std::printf("; d_p = %.4g um (its volume median); the scene's spheres: D10/D50/D90 = %.4g/%.4g/%.4g um by volume\n",
                1e6 * config.diameter, q(0.1), q(0.5), q(0.9));
  }
  const packing::CarveCounts& n = scene.counts;
  const std::string side = config.shell.part ? "outside the part" : "side " + packing::side_name(config.kept_side);
  std::printf("carved: %zu trapped (%s), %zu wall, %zu wall dropped (out of reach), %zu deleted\n", n.trapped,
              side.c_str(), n.wall, n.wall_dropped, n.deleted);
  return scene;
}

int run_pack(const std::string& config_path, const std::string& out, std::optional<long long> seed,
             const std::optional<std::string>& cells, const std::optional<std::string>& stl, const std::string& prov) {
  packing::SceneConfig config = packing::read_scene_config(config_path);
  if (seed) {
    if (*seed < 0) throw Error("--seed " + std::to_string(*seed) + " must be >= 0");
    config.seed = static_cast<std::uint64_t>(*seed);
  }
  if (cells) config.shell.cells = surface::parse_cells(*cells);
  if (stl) {  // PHYSICS.md §5.8
    if (cells) throw Error("--cells applies to TPMS arrays, not to a part (--stl)");
    config.shell.part = surface::load_part(*stl);
    const double length = config.shell.part->box.size().maxCoeff();
    config = at_size(config, length / config.diameter);  // the run keeps its end in t*
    config.shell.cell_size = length;
    config.shell.cells = {1, 1, 1};
    config.shell.calibration.reset();
  }
  check_writable(out);
  const packing::Scene scene = pack(config, prov);
  packing::write_scene(out, scene);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

int report(const evacuation::RunResult& r) {
  if (!r.complete) return 130;
  std::printf("final retention: %.3f %%\nrun directory: %s (summary.json, retention.csv, snapshots.xdmf)\n",
              r.final_retention, r.run_dir.c_str());
  return 0;
}

// The scene's config with the [material], [run] and [protocol] of the config file at path,
// whose [cell] and [bed] must be the scene's: one packed bed, run with other physics or settings.
packing::SceneConfig with_material_and_run(const packing::SceneConfig& scene, const std::string& path) {
  packing::SceneConfig c = packing::read_scene_config(path);
  packing::SceneConfig same_bed = c;
  same_bed.material = scene.material;
  same_bed.run = scene.run;
  same_bed.protocol = scene.protocol;
  if (packing::to_toml(same_bed) != packing::to_toml(scene))
    throw Error("--config " + path + " has a different [cell] or [bed] than the scene (only [material], "
                "[run] and [protocol] may differ)");
  return c;
}

int run_evacuate(const std::string& scene_path, const std::string& out, const Overrides& o, int threads,
                 const std::string& config_path) {
  const packing::Scene scene = packing::read_scene(scene_path);
  const packing::SceneConfig config =
      o.apply(config_path.empty() ? scene.config : with_material_and_run(scene.config, config_path));
  std::printf("scene %s: %zu trapped, %zu wall particles; wall %s, k_c = %g kJ/m^3 (%s Coulomb cap), %lld steps\n",
              scene_path.c_str(), scene.counts.trapped, scene.counts.wall,
              packing::wall_kind_name(config.run.wall).c_str(), kilojoules_per_m3(config.material.cohesion_energy_density),
              dem::coulomb_cap_name(config.material.coulomb_cap).c_str(), static_cast<long long>(config.run.steps));
  return report(evacuation::run_evacuation(scene, config, scene_path, out, threads));
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// A --kc list "0,20,35" (kJ/m³); zero allowed or not (an equilibrium needs cohesion).
std::vector<double> kc_list(const std::string& list, bool zero_allowed) {
  std::vector<double> values;
  for (const std::string& k : split(list)) {
    char* end = nullptr;
    const double v = std::strtod(k.c_str(), &end);
    if (end == k.c_str() || *end != '\0' || !std::isfinite(v) || !(zero_allowed ? v >= 0.0 : v > 0.0))
      throw Error("--kc list: '" + k + "' is not a cohesion energy density " + (zero_allowed ? ">= 0" : "> 0") +
                  " (kJ/m^3)");
    values.push_back(v);
  }
  return values;
}

// A list of positive numbers, none twice: --sizes "20,30,50" (cell edges in d_p), --widths.
// noun: what one item is ("cell edge in particle diameters").
std::vector<double> positive_list(const std::string& list, const std::string& option, const std::string& noun) {
  std::vector<double> values;
  for (const std::string& k : split(list)) {
    char* end = nullptr;
    const double v = std::strtod(k.c_str(), &end);
    if (end == k.c_str() || *end != '\0' || !std::isfinite(v) || !(v > 0.0))
      throw Error(option + " list: '" + k + "' is not a " + noun + " (a number > 0)");
    if (std::find(values.begin(), values.end(), v) != values.end())
      throw Error(option + " list: '" + k + "' is given twice");
    values.push_back(v);
  }
  if (values.empty()) throw Error(option + " list: '" + list + "' names no " + noun);
  return values;
}

std::vector<double> size_list(const std::string& list) {
  return positive_list(list, "--sizes", "cell edge in particle diameters");
}


// A run directory's config.toml and the scene it names, as `evacuate` wrote them.
std::pair<std::string, packing::SceneConfig> run_config(const fs::path& run) {
  std::ifstream in(run / "config.toml");
  std::string first;
  std::getline(in, first);
  const std::string tag = "# scene: ";
  return {first.rfind(tag, 0) == 0 ? first.substr(tag.size()) : "", packing::read_scene_config(run / "config.toml")};
}

// Packs one scene per type (and cell size; with fit_shell a size too small for the config's
// shell gets the thickest it allows, L/6), then runs every type × size × k_c as its own
// tpms_dem process (`evacuate --config` with the job's whole config, written beside the run), as
// many at once as there are cores (each with one thread), and prints the final retentions.
// What is already there is reused where it is what this sweep would make: a scene file of the
// same [cell] and [bed], a finished run (summary.json) or a stopped one (resumed from its
// checkpoint) of the same scene and config (checkpoint_every aside); anything else is refused.
int run_sweep(const std::string& config_path, const std::string& types, const std::string& kcs,
              const std::string& sizes, const std::optional<std::string>& cells, bool fit_shell,
              const std::string& out, const Overrides& o, int jobs, const char* self, const std::string& prov) {
  packing::SceneConfig base = packing::read_scene_config(config_path);
  if (base.shell.part)
    throw Error("--config " + config_path + " is a part (cell.stl): sweep varies TPMS types and cell sizes (run pack "
                "and evacuate for a part)");
  if (cells) base.shell.cells = surface::parse_cells(*cells);
  base = o.apply(base);  // a bad override fails here, before any packing
  std::vector<double> kc_values = kc_list(kcs, true);
  std::vector<surface::TpmsType> type_values;
  for (const std::string& t : split(types)) type_values.push_back(surface::parse_type(t));
  if (kc_values.empty() || type_values.empty()) throw Error("sweep needs at least one type and one k_c");
  std::sort(kc_values.begin(), kc_values.end());
  if (std::adjacent_find(kc_values.begin(), kc_values.end()) != kc_values.end())
    throw Error("--kc list '" + kcs + "' gives a k_c twice");
  for (std::size_t i = 0; i < type_values.size(); ++i)
    if (std::find(type_values.begin(), type_values.begin() + static_cast<std::ptrdiff_t>(i), type_values[i]) !=
        type_values.begin() + static_cast<std::ptrdiff_t>(i))
      throw Error("--types list '" + types + "' gives " + std::string(surface::type_name(type_values[i])) + " twice");
  const std::vector<double> size_values = sizes.empty() ? std::vector<double>{0.0} : size_list(sizes);
  struct Job {
    std::string scene, run, type;
    double size_dp, kc;
    packing::SceneConfig config;
    bool done = false, resume = false;
  };
  std::vector<Job> todo;
  std::vector<std::pair<std::string, packing::SceneConfig>> scenes;  // to pack
  for (double n : size_values) {
    for (surface::TpmsType t : type_values) {
      packing::SceneConfig c = n > 0.0 ? at_size(base, n) : base;
      c.shell.type = t;
      // --fit-shell: a shell thicker than this size allows becomes the thickest allowed, L/6.
      if (const double t_max = surface::max_thickness(c.shell.cell_size); fit_shell && c.shell.thickness > t_max) {
        if (t == type_values.front())
          std::printf("sweep: L = %g d_p takes a shell of at most L/6 = %.4g d_p: its shell is that, not %.4g d_p\n",
                      c.shell.cell_size / c.diameter, t_max / c.diameter, c.shell.thickness / c.diameter);
        c.shell.thickness = t_max;
      }
      try {
        packing::validate(c);
      } catch (const Error& e) {
        throw Error((n > 0.0 ? "--sizes " + exact(n) + ": " : std::string()) + e.what());
      }
      const std::string name = std::string(surface::type_name(t)) + (n > 0.0 ? "_L" + exact(n) : "");
      const std::string scene_path = (fs::path(out) / (name + ".h5")).string();
      if (!fs::exists(scene_path)) {
        scenes.push_back({scene_path, c});
      } else if (packing::SceneConfig stored = packing::read_scene(scene_path).config;
                 (stored.material = c.material, stored.run = c.run, stored.protocol = c.protocol,
                  packing::to_toml(stored) != packing::to_toml(c))) {
        throw Error("sweep: '" + scene_path + "' exists with another [cell] or [bed] (remove it and its runs, or "
                    "choose another --out)");
      }
      for (double kc : kc_values) {
        Job j{scene_path, (fs::path(out) / (name + "_kc" + exact(kc))).string(), std::string(surface::type_name(t)),
              n > 0.0 ? n : c.shell.cell_size / c.diameter, kc, c};
        j.config.material.cohesion_energy_density = joules_per_m3(kc);
        // As the run will read it back from <run>.toml (a vibration given by its peak
        // acceleration comes back as its amplitude), so that a second sweep compares like with like.
        j.config = packing::parse_scene_config(packing::to_toml(j.config), j.run + ".toml");
        const fs::path run(j.run);
        j.done = fs::exists(run / "summary.json");
        j.resume = !j.done && fs::exists(run / "checkpoint.bin");
        if (j.done || j.resume) {
          auto [scene_of_run, made] = run_config(run);
          made.run.checkpoint_every = j.config.run.checkpoint_every;
          std::error_code ec;
          if (fs::weakly_canonical(scene_of_run, ec) != fs::weakly_canonical(scene_path, ec) ||
              packing::to_toml(made) != packing::to_toml(j.config))
            throw Error("sweep: '" + j.run + "' was made from another scene or with other settings than this sweep's "
                        "(remove it, or choose another --out)");
        }
        todo.push_back(std::move(j));
      }
    }
  }
  fs::create_directories(out);
  check_writable(fs::path(out) / "sweep.csv");
  for (const auto& [path, c] : scenes) packing::write_scene(path, pack(c, prov));
  for (const Job& j : todo) {
    if (j.done || j.resume) continue;
    // A run of this sweep that died before its first checkpoint leaves a directory nothing can
    // continue: it goes. Anything else in the way is left alone (and evacuate refuses it).
    std::error_code ec;
    if (fs::exists(fs::path(j.run) / "config.toml", ec) && !fs::exists(fs::path(j.run) / "checkpoint.bin", ec) &&
        fs::weakly_canonical(run_config(j.run).first, ec) == fs::weakly_canonical(j.scene, ec))
      fs::remove_all(j.run, ec);
    write_text_atomically(j.run + ".toml", packing::to_toml(j.config));
  }
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::printf("sweep: %zu runs, %d at a time\n", todo.size(), jobs);
  for (const Job& j : todo)
    if (j.done) std::printf("reused %s (finished)\n", j.run.c_str());
  std::size_t next = 0, running = 0;
  int failures = 0;
  std::vector<std::pair<pid_t, std::size_t>> children;
  while (next < todo.size() || running > 0) {
    while (running < static_cast<std::size_t>(jobs) && next < todo.size()) {
      const Job& j = todo[next];
      if (j.done) {
        ++next;
        continue;
      }
      std::vector<std::string> args = {self, "evacuate", "--threads", "1"};
      if (j.resume) args.insert(args.end(), {"--resume", j.run});
      else args.insert(args.end(), {"--scene", j.scene, "--out", j.run, "--config", j.run + ".toml"});
      // What this process has printed but not yet written would be written again by the child.
      std::fflush(stdout);
      std::fflush(stderr);
      const pid_t pid = fork();
      if (pid == 0) {
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        const std::string log = j.run + ".log";
        std::freopen(log.c_str(), j.resume ? "a" : "w", stdout);
        std::freopen(log.c_str(), "a", stderr);
        execv(self, argv.data());
        _exit(127);
      }
      children.push_back({pid, next});
      std::printf("%s %s (k_c = %g)\n", j.resume ? "resumed" : "started", j.run.c_str(), j.kc);
      std::fflush(stdout);
      ++next, ++running;
    }
    int status = 0;
    const pid_t done = wait(&status);
    if (done < 0) break;
    --running;
    for (const auto& [pid, k] : children)
      if (pid == done && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
        ++failures;
        std::fprintf(stderr, "tpms_dem: sweep run %s failed (see %s.log)\n", todo[k].run.c_str(), todo[k].run.c_str());
      }
  }
  write_file_atomically(fs::path(out) / "sweep.csv", [&](std::FILE* f) {
    std::fprintf(f, "type,size_dp,kc_kJ_per_m3,run_dir,final_retention_percent\n");
    for (const Job& j : todo) {
      double final = NAN;
      std::ifstream summary(fs::path(j.run) / "summary.json");
      if (summary) {
        const nlohmann::json s = nlohmann::json::parse(summary, nullptr, false);
        if (s.is_object() && s.contains("final_retention_percent")) final = s["final_retention_percent"].get<double>();
      }
      std::fprintf(f, "%s,%g,%g,%s,%.6f\n", j.type.c_str(), j.size_dp, j.kc, j.run.c_str(), final);
      std::printf("%-10s L = %4g d_p  k_c = %5g kJ/m^3  final retention %.3f %%\n", j.type.c_str(), j.size_dp, j.kc,
                  final);
    }
  });
  std::printf("wrote %s\n", (fs::path(out) / "sweep.csv").c_str());
  return failures == 0 ? 0 : 1;
}

// openings: the narrowest gap on each trapped sphere's widest way out, from the geometry alone
// (packing/openings.hpp, docs/OPENINGS.md): the share of the powder behind each width.
int run_openings(const std::string& scene_path, double voxel, const std::string& widths, const std::string& out) {
  const std::vector<double> below = positive_list(widths, "--widths", "width in particle diameters");
  // At most half a diameter: two wall centres never share a voxel then (docs/OPENINGS.md).
  if (!(voxel > 0.0 && voxel <= 0.5))
    throw Error("--voxel " + exact(voxel) + " is not allowed (allowed: 0 < voxel <= 0.5 d_p)");
  const packing::Scene scene = packing::read_scene(scene_path);
  const double d = scene.config.diameter;
  packing::OpeningsGrid grid;
  const auto started = std::chrono::steady_clock::now();
  const std::vector<double> width = packing::exit_widths(scene, voxel, &grid, [](const std::string& stage) {
    std::fprintf(stderr, "openings: %s\n", stage.c_str());
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::size_t n = width.size();  // the trapped spheres: the scene's first n
  std::printf("openings of %s: %zu trapped spheres, voxel %g d_p, %dx%dx%d voxels, %.1f s\n", scene_path.c_str(), n,
              voxel, grid.n[0], grid.n[1], grid.n[2], seconds);
  if (n == 0) return 0;
  std::size_t sealed = 0, open = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sealed += width[i] < 2.0 * scene.radius[i];
    open += std::isinf(width[i]);
  }
  const auto percent = [n](std::size_t k) { return 100.0 * static_cast<double>(k) / static_cast<double>(n); };
  std::printf("sealed (exit narrower than the sphere itself): %.2f %%\n", percent(sealed));
  std::printf("exit_width_below_dp percent_of_trapped\n");
  for (const double w : below)
    std::printf("%g %.2f\n", w, percent(std::count_if(width.begin(), width.end(), [&](double x) { return x < w * d; })));
  std::printf("pocket opens onto a box face: %.2f %%\n", percent(open));
  if (out.empty()) return 0;
  write_file_atomically(out, [&](std::FILE* f) {
    std::fprintf(f, "id,x_m,y_m,z_m,diameter_m,exit_width_dp\n");
    for (std::size_t i = 0; i < n; ++i) {
      char exit_width[32] = "inf";
      if (!std::isinf(width[i])) std::snprintf(exit_width, sizeof exit_width, "%.4f", width[i] / d);
      std::fprintf(f, "%lld,%.9g,%.9g,%.9g,%.9g,%s\n", static_cast<long long>(scene.id[i]), scene.x[i][0],
                   scene.x[i][1], scene.x[i][2], 2.0 * scene.radius[i], exit_width);
    }
  });
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

int run_export(const std::string& scene_path, const std::string& out, const Overrides& o) {
  const packing::Scene scene = packing::read_scene(scene_path);
  const packing::SceneConfig config = o.apply(scene.config);
  liggghts::check_exportable(config);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw Error("cannot create '" + out + "': " + ec.message());
  liggghts::export_liggghts(scene, config, out);
  std::printf("wrote %s/data.liggghts and %s/in.evacuate (run: %s/run.sh [NP]; read back: tpms_dem import-run "
              "--liggghts %s --out RUN_DIR)\n",
              out.c_str(), out.c_str(), out.c_str(), out.c_str());
  return 0;
}

std::vector<int> atom_types(const std::string& list, const std::string& option) {
  std::vector<int> types;
  for (const std::string& item : split(list)) {
    char* end = nullptr;
    const long t = std::strtol(item.c_str(), &end, 10);
    if (end == item.c_str() || *end != '\0' || t < 1 || t > 1000000)
      throw Error(option + ": '" + item + "' is not an atom type (an integer >= 1)");
    types.push_back(static_cast<int>(t));
  }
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

int run_import(const std::string& file, const std::string& out, const std::string& frozen,
               const std::string& mobile, const std::string& units, const std::string& config_path,
               const std::string& prov) {
  liggghts::LiggghtsImportOptions o;
  o.frozen_types = atom_types(frozen, "--frozen-types");
  o.mobile_types = atom_types(mobile, "--mobile-types");
  try {
    o.units = liggghts::parse_lammps_units(units);
  } catch (const Error& e) {
    throw Error(std::string("--units: ") + e.what());
  }
  if (!config_path.empty()) o.config = packing::read_scene_config(config_path);
  check_writable(out);
  const liggghts::ImportedScene in = liggghts::import_liggghts(file, o, prov);
  const packing::Scene& s = in.scene;
  const packing::SceneConfig& c = s.config;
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

// For runs made to their end (--stop-at-rest false): where the rest rule would have ended
// each, what it would have held, and what the run still lost after that point.
int run_rest_check(const std::vector<std::string>& dirs) {
  // Every run is read before anything is printed, so a bad one gives only its error.
  std::vector<std::pair<std::vector<evacuation::RetentionRow>, std::size_t>> checked;
  for (const std::string& d : dirs) {
    std::vector<evacuation::RetentionRow> rows = evacuation::read_retention(fs::path(d) / "retention.csv");
    if (rows.empty()) throw Error("'" + d + "/retention.csv' has no rows");
    const packing::SceneConfig c = packing::read_scene_config(fs::path(d) / "config.toml");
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

int run_import_run(const std::string& case_dir, const std::string& out) {
  const liggghts::RunImport r = liggghts::import_liggghts_run(case_dir, out);
  std::printf("read %s (LIGGGHTS on %d process%s): %zu outputs to step %lld, retention %.4f%%\n", case_dir.c_str(),
              r.processes, r.processes == 1 ? "" : "es", r.outputs, static_cast<long long>(r.last_step),
              r.final_retention);
  if (!r.complete)
    std::printf("note: the run stopped before the case's last step; %s has no summary.json\n", out.c_str());
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

int run_contact_curve(const std::string& kcs, const std::string& config_path) {
  const packing::SceneConfig c =
      config_path.empty() ? packing::SceneConfig{} : packing::read_scene_config(config_path);
  std::printf("kc_kJ_per_m3 overlap_over_d force_over_weight\n");
  for (const double v : kc_list(kcs, false)) {
    dem::Material m = c.material;
    m.cohesion_energy_density = joules_per_m3(v);
    dem::validate(m);
    const evacuation::ContactCurvePoint p = evacuation::settle_cohesive_pair(m, c.diameter);
    std::printf("%g %.6e %.4f\n", v, p.overlap_over_d, p.force_over_weight);
  }
  return 0;
}

// calibrate: the heap test at every k_c and seed, the table of angles, the CSV, and, given a
// measured angle, the k_c that matches it.
int run_calibrate(const std::string& config_path, const std::string& kcs, const std::string& seeds,
                  std::optional<double> angle, const calibration::HeapTestOptions& o, const std::string& out, int threads) {
  const packing::SceneConfig c = packing::read_scene_config(config_path);
  std::vector<double> kc_values = kc_list(kcs, true);
  std::sort(kc_values.begin(), kc_values.end());
  if (kc_values.empty() || std::adjacent_find(kc_values.begin(), kc_values.end()) != kc_values.end())
    throw Error("--kc list '" + kcs + "' must name each k_c once");
  std::vector<std::uint64_t> seed_values;
  for (const std::string& k : split(seeds)) {
    char* end = nullptr;
    const long long v = std::strtoll(k.c_str(), &end, 10);
    if (end == k.c_str() || *end != '\0' || v < 0)
      throw Error("--seeds list: '" + k + "' is not a seed (an integer >= 0)");
    seed_values.push_back(static_cast<std::uint64_t>(v));
  }
  if (seed_values.empty()) throw Error("--seeds list is empty (allowed: one or more integers >= 0)");
  if (angle && !(*angle > 0.0 && *angle < 90.0))
    throw Error("--angle " + exact(*angle) + " deg is not allowed (allowed: 0 < angle < 90)");
  if (angle && kc_values.size() < 2) throw Error("--angle needs at least two k_c values in --kc to match it");
  if (std::filesystem::exists(out)) throw Error("'" + out + "' exists: give a new file for --out");
  std::printf("heap test (PHYSICS.md §8): base radius %g d_p, column %g base radii high, material and bed of %s\n",
              o.base_radius_dp, o.column_height, config_path.c_str());
  std::printf("kc_kJ_per_m3 seed angle_deg apex_over_d heap_spheres column_spheres t_end_s at_rest stands wall_s\n");
  std::string csv = "kc_kJ_per_m3,seed,angle_deg,apex_over_d,heap_spheres,column_spheres,t_end_s,at_rest,stands,wall_s\n";
  std::vector<calibration::AngleAtKc> curve;
  for (const double kc : kc_values) {
    calibration::AngleAtKc at{joules_per_m3(kc), {}};
    for (const std::uint64_t seed : seed_values) {
      evacuation::ProgressBar bar("heap k_c " + exact(kc) + " seed " + std::to_string(seed));
      const calibration::HeapTestResult r = calibration::run_heap_test(
          c, joules_per_m3(kc), seed, o, threads, [&](double t, double end) { bar.update(t / end, "t = " + exact(std::round(t * 1e4) / 1e4) + " s"); });
      bar.finish();
      char row[256];
      std::snprintf(row, sizeof row, "%g,%llu,%.4f,%.4f,%zu,%zu,%.4f,%s,%s,%.1f", kc, static_cast<unsigned long long>(seed),
                    r.angle.degrees, r.angle.apex / c.diameter, r.angle.spheres, r.column, r.time,
                    r.at_rest ? "true" : "false", r.stands ? "true" : "false", r.seconds);
      csv += std::string(row) + "\n";
      std::string line = row;
      std::replace(line.begin(), line.end(), ',', ' ');
      std::printf("%s%s%s\n", line.c_str(), r.stands ? "   (the column stands: cohesion holds a steep face, reported as 90 deg)" : "",
                  r.at_rest ? "" : "   (not at rest by the end: the angle is that of a moving heap)");
      std::fflush(stdout);
      at.degrees.push_back(r.angle.degrees);
    }
    curve.push_back(at);
  }
  write_text_atomically(out, csv);
  std::printf("\nk_c (kJ/m^3)  angle of repose (deg), mean +- sd over %zu packing(s)\n", seed_values.size());
  for (const calibration::AngleAtKc& a : curve) std::printf("%12g  %.2f +- %.2f\n", kilojoules_per_m3(a.kc), a.mean(), a.sd());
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

int main(int argc, char** argv) {
  set_runtime_environment(argv);
  CLI::App app{"tpms_dem: powder evacuation from TPMS cells (DEM)"};
  app.set_version_flag("--version", std::string("tpms_dem ") + TPMS_VERSION);
  app.require_subcommand(1);
  const std::string prov = provenance(argc, argv);

  std::string config, out, scene, resume, types = "schwarz_p,gyroid", kcs = "0,35", sizes;
  std::optional<long long> seed;
  std::optional<std::string> cells, stl;
  int threads = 0, jobs = 0;
  bool liggghts = false, fit_shell = false;
  Overrides o;

  CLI::App* pack = app.add_subcommand("pack", "pack and carve a bed: scene config (TOML) -> scene file (HDF5)");
  pack->add_option("--config", config, "scene config, e.g. data/scenes/default.toml")->required();
  pack->add_option("--out", out, "scene file to write")->required();
  pack->add_option("--seed", seed, "random seed (overrides the config's)");
  pack->add_option("--cells", cells, "array of cells NxMxK (overrides the config's [cell] cells), e.g. 2x2x2");
  pack->add_option("--stl", stl, "a part (binary STL, mm) instead of the config's [cell]: its wall thickness the "
                                 "config's, L its box's longest edge");

  CLI::App* evac = app.add_subcommand("evacuate", "run the evacuation of a scene into a run directory");
  evac->add_option("--scene", scene, "scene file from 'tpms_dem pack'");
  evac->add_option("--out", out, "run directory to create");
  evac->add_option("--resume", resume,
                   "continue a stopped run from its run directory (with --steps N: take a run, also a finished one, "
                   "on to step N)");
  evac->add_option("--threads", threads, "threads (default: all cores)");
  evac->add_option("--config", config,
                   "take [material], [run] and [protocol] from this scene config (same [cell] and [bed])");
  o.add(*evac);

  CLI::App* sweep = app.add_subcommand("sweep", "types x cell sizes x k_c, independent runs in parallel (finished ones reused)");
  sweep->add_option("--config", config, "scene config the runs share")->required();
  sweep->add_option("--types", types, "comma-separated types")->capture_default_str();
  sweep->add_option("--kc", kcs, "comma-separated k_c list (kJ/m^3)")->capture_default_str();
  sweep->add_option("--out", out, "directory for the scenes and run directories")->required();
  sweep->add_option("--jobs", jobs, "runs at once (default: the core count)");
  sweep->add_option("--sizes", sizes, "comma-separated cell edges in particle diameters, e.g. 20,30,50 (default: the "
                                      "config's; steps and outputs scaled to the same t*)");
  sweep->add_option("--cells", cells, "array of cells NxMxK (overrides the config's [cell] cells)");
  sweep->add_flag("--fit-shell", fit_shell,
                  "where a size's thickest allowed shell (L/6) is thinner than the config's, use it (default: refuse)");
  o.add(*sweep, false);

  CLI::App* exp = app.add_subcommand("export", "write a scene as a LIGGGHTS case");
  exp->add_flag("--liggghts", liggghts, "a LIGGGHTS 3.8.0 data file and in.evacuate script")->required();
  exp->add_option("--scene", scene, "scene file")->required();
  exp->add_option("--out", out, "directory to write into")->required();
  o.add(*exp);

  double openings_voxel = 0.25;
  std::string openings_widths = "1,2,3,5,10";
  CLI::App* opn = app.add_subcommand(
      "openings", "the narrowest gap on each trapped sphere's way out, from the scene's geometry (no run)");
  opn->add_option("--scene", scene, "scene file")->required();
  opn->add_option("--voxel", openings_voxel, "voxel edge in d_p (0 < voxel <= 0.5)")->capture_default_str();
  opn->add_option("--widths", openings_widths, "exit widths (d_p) to count the powder behind")->capture_default_str();
  opn->add_option("--out", out, "CSV to write: each trapped sphere's exit width (d_p; inf: open)");

  std::string data_file, frozen_types = "1", mobile_types, units = "si";
  CLI::App* imp = app.add_subcommand("import", "read a LIGGGHTS data file (atom_style granular) as a scene file");
  imp->add_option("--liggghts", data_file, "the LIGGGHTS data file")->required();
  imp->add_option("--out", out, "scene file to write")->required();
  imp->add_option("--frozen-types", frozen_types, "comma-separated atom types of the frozen wall particles")
      ->capture_default_str();
  imp->add_option("--mobile-types", mobile_types, "comma-separated atom types of the trapped powder (default: all others)");
  imp->add_option("--units", units, "the file's LIGGGHTS units: si or micro")->capture_default_str();
  imp->add_option("--config", config,
                  "scene config for the material, shell and run (default: the study's, the cell from the box)");

  std::string case_dir;
  CLI::App* imp_run = app.add_subcommand("import-run", "read a LIGGGHTS run of an exported case as a run directory");
  imp_run->add_option("--liggghts", case_dir, "the case directory (export --liggghts), after ./run.sh")->required();
  imp_run->add_option("--out", out, "run directory to create")->required();

  std::string curve_kcs = "10,20,25,30,35,37,38,39,40,45";
  CLI::App* curve = app.add_subcommand("contact-curve", "PHYSICS.md §2 check: equilibrium overlap and force against k_c");
  curve->add_option("--kc", curve_kcs, "comma-separated k_c list (kJ/m^3)")->capture_default_str();
  curve->add_option("--config", config, "take the material from this scene config (default: the paper's)");

  std::vector<std::string> rest_dirs;
  CLI::App* rest = app.add_subcommand(
      "rest-check", "for runs made to the end: where the stop-at-rest rule would have ended them, and what they lost after");
  rest->add_option("run_dirs", rest_dirs, "run directories")->required();

  std::string heap_kcs = "0,10,20,35,45", heap_seeds = "1,2,3";
  std::optional<double> heap_angle;
  calibration::HeapTestOptions heap;
  CLI::App* cal = app.add_subcommand(
      "calibrate", "k_c from an angle of repose: the fixed-base heap test over k_c and packings (PHYSICS.md §8)");
  cal->add_option("--config", config, "scene config whose [material], [bed] and [run] time step the heaps use")->required();
  cal->add_option("--kc", heap_kcs, "comma-separated k_c list (kJ/m^3)")->capture_default_str();
  cal->add_option("--seeds", heap_seeds, "comma-separated packing seeds (the spread is the uncertainty)")->capture_default_str();
  cal->add_option("--angle", heap_angle, "a measured angle of repose (deg): print the k_c that matches it");
  cal->add_option("--base-radius", heap.base_radius_dp, "base radius in d_p")->capture_default_str();
  cal->add_option("--column-height", heap.column_height, "column height in base radii")->capture_default_str();
  cal->add_option("--out", out, "CSV file to write (one row per heap)")->required();
  cal->add_option("--threads", threads, "threads (default: all cores)");

  return run_command_line(app, argc, argv, "tpms_dem", [&] {
    if (threads < 0) throw Error("--threads " + std::to_string(threads) + " must be >= 0");
    if (pack->parsed()) return run_pack(config, out, seed, cells, stl, prov);
    if (evac->parsed()) {
      if (!resume.empty()) {
        if (!scene.empty() || !out.empty() || !config.empty())
          throw Error("--resume takes the run directory alone (no --scene/--out/--config)");
        Overrides others = o;
        others.steps.reset();
        if (others.any())
          throw Error("--resume continues the run with its own settings: only --steps (a later end) and --threads "
                      "may be given with it");
        return report(evacuation::resume_evacuation(resume, threads, o.steps));
      }
      if (scene.empty() || out.empty()) throw Error("evacuate needs --scene and --out (or --resume RUN_DIR)");
      return run_evacuate(scene, out, o, threads, config);
    }
    // The runs start this very program again, wherever it was started from (PATH, a build tree).
    if (sweep->parsed())
      return run_sweep(config, types, kcs, sizes, cells, fit_shell, out, o, jobs, "/proc/self/exe", prov);
    if (exp->parsed()) return run_export(scene, out, o);
    if (opn->parsed()) return run_openings(scene, openings_voxel, openings_widths, out);
    if (imp->parsed()) return run_import(data_file, out, frozen_types, mobile_types, units, config, prov);
    if (imp_run->parsed()) return run_import_run(case_dir, out);
    if (rest->parsed()) return run_rest_check(rest_dirs);
    if (cal->parsed()) return run_calibrate(config, heap_kcs, heap_seeds, heap_angle, heap, out, threads);
    return run_contact_curve(curve_kcs, config);
  });
}
