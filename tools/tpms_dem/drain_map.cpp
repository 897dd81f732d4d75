// tpms_dem drain-map: where a part's powder stays, from its geometry and the powder's rules
// measured in DEM (drainage/drain_map.hpp, docs/DRAIN_MAP.md), for one build direction or a
// search over many.
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "common/error.hpp"
#include "common/number_list.hpp"
#include "common/number_text.hpp"
#include "common/output_file.hpp"
#include "config_options.hpp"
#include "drainage/drain_map.hpp"
#include "drainage/extract.hpp"
#include "drainage/void_space.hpp"
#include "surface/stl.hpp"

namespace tpms::cli {
namespace {

struct Options {
  std::string config = default_scene(), stl, out, orientations, rules = installed_data("drain_rules.csv"), extract;
  double voxel = 0.5;
  int threads = 0;
  bool explain = false, band = false;
  ConfigOptions settings;
};

// "N" (directions spread over the sphere) or a comma-separated list of directions ("[001],[111]").
std::vector<std::pair<Vec3, std::string>> build_directions(const std::string& text, const Vec3& config_up) {
  std::vector<std::pair<Vec3, std::string>> out;
  if (text.empty()) return {{config_up, config::direction_text(config_up)}};
  if (text.find_first_not_of("0123456789") == std::string::npos) {
    const long n = std::stol(text.substr(0, 9));
    if (n < 1 || n > 1000 || text.size() > 9)
      throw Error("--orientations " + text +
                  " is not allowed (allowed: 1 to 1000 directions, or a list such as "
                  "\"[001],[111]\")");
    for (const Vec3& u : drainage::sphere_directions(static_cast<int>(n))) {
      char label[64];  // three decimals, no "-0"
      const auto c = [](double x) { return std::abs(x) < 5e-4 ? 0.0 : x; };
      std::snprintf(label, sizeof label, "[%.3f, %.3f, %.3f]", c(u[0]), c(u[1]), c(u[2]));
      out.push_back({u, label});
    }
    return out;
  }
  std::size_t start = 0;
  int depth = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] == '[') ++depth;
    if (i < text.size() && text[i] == ']') --depth;
    if (i == text.size() || (text[i] == ',' && depth == 0)) {
      const std::string item = text.substr(start, i - start);
      if (item.empty())
        throw Error("--orientations \"" + text + "\" has an empty item (allowed: directions such as \"[001],[111]\")");
      out.push_back({config::parse_direction(item, "--orientations"), item});
      start = i + 1;
    }
  }
  return out;
}

std::size_t available_memory() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::size_t kb = 0;
  while (in >> key >> kb) {
    if (key == "MemAvailable:") return kb * 1024;
    in.ignore(256, '\n');
  }
  return static_cast<std::size_t>(sysconf(_SC_PHYS_PAGES)) * static_cast<std::size_t>(sysconf(_SC_PAGE_SIZE));
}

// --extract: the part's solid in a box (six numbers, mm, the scene's frame) as a binary STL.
int extract(const Options& o, const config::SceneConfig& c, const std::string& provenance) {
  if (!o.orientations.empty()) throw Error("--orientations does not apply with --extract (it writes an STL, no map)");
  const std::vector<double> x = number_list(o.extract, "--extract", {.noun = "a coordinate in mm", .min = -1e300});
  if (x.size() != 6 || !(x[3] > x[0] && x[4] > x[1] && x[5] > x[2]))
    throw Error("--extract \"" + o.extract +
                "\" is not a box (allowed: x0,y0,z0,x1,y1,z1 in mm with x1 > x0, y1 > y0, z1 > z0)");
  if (std::filesystem::path(o.out).extension() != ".stl")
    throw Error("--out " + o.out + " is not allowed with --extract (allowed: a file name ending in .stl)");
  check_writable(o.out);
  const surface::Box box{Vec3(x[0], x[1], x[2]) / 1e3, Vec3(x[3], x[4], x[5]) / 1e3};
  const surface::TriangleMesh mesh = drainage::extract_region(c, box);
  surface::write_binary_stl(o.out, mesh, "tpms_dem drain-map --extract " + o.extract);
  std::printf("wrote %s: %zu triangles; run it: tpms_dem pack --config ... --stl %s (%s)\n", o.out.c_str(),
              mesh.triangles.size(), o.out.c_str(), provenance.c_str());
  return 0;
}

int drain_map(const Options& o, const std::string& provenance) {
  using clock = std::chrono::steady_clock;
  const auto started = clock::now();
  config::SceneConfig c = config::read_scene_config(o.config, o.settings.settings());
  if (!o.stl.empty()) c = with_stl_part(c, o.stl, o.settings.settings());
  if (any_periodic(c.shell.periodic))
    throw Error("drain-map does not take cell.periodic = \"" + periodic_text(c.shell.periodic) +
                "\": its exits are the box's faces (map a block of cells as wide as the part instead)");
  if (!o.extract.empty()) return extract(o, c, provenance);
  const double d = c.diameter;
  const double thickness_dp = c.shell.thickness / d;
  if (!(o.voxel >= 0.125 && o.voxel <= thickness_dp))
    throw Error("--voxel " + exact(o.voxel) + " d_p is not allowed (allowed: 0.125 to " + exact(thickness_dp) +
                " d_p, the wall thickness [cell] thickness, so that no wall is thinner than a voxel)");
  if (o.threads < 0) throw Error("--threads " + std::to_string(o.threads) + " is not allowed (allowed: >= 0)");
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const auto directions = build_directions(o.orientations, c.protocol.up);
  const drainage::RuleTable table = drainage::RuleTable::read(o.rules);
  const drainage::Rule rule = table.at(c.material.cohesion_energy_density / 1e3);
  const voxel::VoxelGrid probe = voxel::VoxelGrid::centred(surface::clip_box(c.shell), o.voxel * d, "drain-map");
  // The peak measured, 8.6-9.6 bytes a voxel (docs/DRAIN_MAP.md, "Speed and memory": the void
  // mask, clearances, widest ways and pocket cores, 1 + 2 + 2 + 4 bytes), with a margin. The
  // band's two maps are made after the first one's work is freed: the same peak (9.4 bytes a
  // voxel with and without --band between 240^3 and 360^3 voxels).
  constexpr double kBytesPerVoxel = 11.0;
  const double need = kBytesPerVoxel * static_cast<double>(probe.count());
  const double have = static_cast<double>(available_memory());
  if (need > 0.9 * have)
    throw Error("the drain-map grid of " + surface::cells_text(probe.n()) + " voxels at --voxel " + exact(o.voxel) +
                " d_p needs about " + exact(std::round(need / 1e8) / 10.0) + " GB (allowed: 90 % of the " +
                exact(std::round(have / 1e8) / 10.0) + " GB available): take a larger voxel");
  std::filesystem::path out(o.out);
  if (std::filesystem::exists(out) && !std::filesystem::is_directory(out))
    throw Error("--out " + o.out + " is a file (allowed: a directory to write the map into)");
  std::filesystem::path existing = std::filesystem::absolute(out);  // the directories missing are made at the end
  while (!std::filesystem::exists(existing)) existing = existing.parent_path();
  if (!std::filesystem::is_directory(existing) || ::access(existing.c_str(), W_OK) != 0)
    throw Error("--out " + o.out + " cannot be written (" + existing.string() + " is not a writable directory)");

  // The powder's mass by class needs its packing fraction.
  c = with_poured_packing(c, c.material.cohesion_energy_density, c.seed, o.threads);
  std::printf(
      "drain-map: %s; %dx%dx%d voxels of %g d_p (%.3g um), about %.2g GB\n",
      c.shell.part ? ("part " + c.shell.part->source.filename().string()).c_str() : surface::describe(c.shell).c_str(),
      probe.n()[0], probe.n()[1], probe.n()[2], o.voxel, 1e6 * o.voxel * d, need / 1e9);
  std::printf(
      "rule: k_c %g kJ/m^3: w_c = %.3g d_p (every packing clogs at %.3g, flows from %.3g), angle of repose "
      "%.3g deg%s\n",
      rule.kc, rule.critical_width_dp, rule.clog_width_dp, rule.flow_width_dp, rule.repose_deg,
      o.explain ? "" : " (--explain: where they come from)");
  if (o.explain) {
    std::printf("  %s\n", rule.explanation.c_str());
    if (!table.material().empty()) std::printf("  the rules' powder: %s\n", table.material().c_str());
  }
  // The rules' spread of sizes against the powder's (docs/DRAIN_MAP.md, "The rules against the
  // size distribution": a spread moves w_c by up to a quarter).
  const auto powder = [](double sigma) {
    return sigma == 0.0 ? std::string("a powder of one size")
                        : "a powder with a spread of sizes (sigma of ln d " + exact(sigma) + ")";
  };
  const std::optional<double> sigma = !c.sizes            ? std::optional(0.0)
                                      : c.sizes->is_table() ? std::nullopt
                                                            : std::optional(std::round(100.0 * c.sizes->sigma()) / 100.0);
  if (sigma != table.size_spread())
    std::printf(
        "note: the rules were measured with %s, this is %s, its widths in d_p in its volume median (%.3g um); "
        "a spread of sizes moves w_c (docs/DRAIN_MAP.md, \"The rules against the size distribution\"); the "
        "bundled rules of %s: --rules %s\n",
        powder(table.size_spread()).c_str(), sigma ? powder(*sigma).c_str() : "a powder with a table of sizes",
        1e6 * d, c.sizes ? "a spread of sizes" : "one size",
        installed_data(c.sizes ? "drain_rules_spread_15_45.csv" : "drain_rules.csv").c_str());
  std::fflush(stdout);
  const auto stage = [&](const std::string& s) {
    std::fprintf(stderr, "drain-map: %s (%.1f s)\n", s.c_str(),
                 std::chrono::duration<double>(clock::now() - started).count());
  };
  stage("voxelising the void space");
  auto throats = std::make_unique<const drainage::ThroatMap>(drainage::void_space(c, o.voxel * d),
                                                             rule.critical_width_dp * d, stage);
  const voxel::VoxelGrid grid = throats->grid();
  // One flood per direction, as many at a time as there are threads (each flood is serial and
  // needs 3 bytes a voxel); the best direction's map is kept (the first given among equals).
  std::vector<drainage::Retained> ranking(directions.size());
  std::vector<drainage::VoxelClass> map;
  std::size_t done = 0, best_index = 0;
#pragma omp parallel for schedule(dynamic, 1) if (directions.size() > 1)
  for (std::size_t i = 0; i < directions.size(); ++i) {
    std::vector<drainage::VoxelClass> classes = throats->classify(directions[i].first, rule.repose_deg);
    ranking[i] = drainage::count_classes(classes, directions[i].first, directions[i].second);
#pragma omp critical
    {
      const std::size_t kept = map.empty() ? 0 : ranking[best_index].retained_voxels();
      if (map.empty() || ranking[i].retained_voxels() < kept ||
          (ranking[i].retained_voxels() == kept && i < best_index)) {
        map.swap(classes);
        best_index = i;
      }
      if (directions.size() > 1)
        stage(std::to_string(++done) + " of " + std::to_string(directions.size()) + " directions (up " +
              directions[i].second + ": " + std::to_string(ranking[i].retained_percent()) + " %)");
    }
  }
  std::stable_sort(ranking.begin(), ranking.end(), [](const drainage::Retained& a, const drainage::Retained& b) {
    return a.retained_voxels() < b.retained_voxels();
  });
  throats.reset();  // its byte a voxel is not needed for the band, the regions and the files
  const drainage::Retained& best = ranking.front();
  std::optional<drainage::Band> band;
  if (o.band) {  // the best direction again at each end of the rule's band of widths
    std::array<std::vector<drainage::VoxelClass>, 2> ends;
    const std::array<double, 2> widths{rule.clog_width_dp, rule.flow_width_dp};
    for (int e = 0; e < 2; ++e) {
      stage("the band: the map at " + exact(widths[e]) + " d_p");
      const drainage::ThroatMap at(drainage::void_space(c, o.voxel * d), widths[e] * d, stage);
      ends[e] = at.classify(best.up, rule.repose_deg);
    }
    band = drainage::band_of(rule, ends[0], ends[1], best);
  }
  stage("retained regions");
  const std::vector<drainage::Region> regions = drainage::retained_regions(grid, map, 10);
  const double seconds = std::chrono::duration<double>(clock::now() - started).count();
  std::filesystem::create_directories(out);
  const double cell = std::pow(grid.voxel(), 3);
  const drainage::Band* band_or_none = band ? &*band : nullptr;
  drainage::write_summary(out / "summary.json", c, rule, grid, best, regions, ranking, band_or_none, seconds);
  drainage::write_vti(out / "drain_map.vti", grid, map, band_or_none);
  drainage::write_vdb(out / "drain_map.vdb", grid, map, provenance);
  if (ranking.size() > 1) drainage::write_ranking(out / "orientations.csv", c, cell, ranking);
  const auto pct = [&](int k) { return 100.0 * best.voxels[k] / std::max<std::size_t>(1, best.void_voxels()); };
  std::printf(
      "up %s: %.2f %% of the powder stays (%.3g mg of %.3g mg): pocket %.2f %%, behind a throat %.2f %%, "
      "enclosed %.2f %%\n",
      best.label.c_str(), best.retained_percent(), 1e6 * drainage::powder_mass(c, best.retained_voxels() * cell),
      1e6 * drainage::powder_mass(c, best.void_voxels() * cell), pct(2), pct(3), pct(4));
  if (band)
    std::printf(
        "band: %.2f %% stays where every packing clogs (w = %.3g d_p), %.2f %% where every one flows (%.3g d_p); "
        "expected %.2f %%; %.2f %% of the powder is a coin toss\n",
        band->at_clog.retained_percent(), band->clog_width_dp, band->at_flow.retained_percent(), band->flow_width_dp,
        band->expected_percent(best),
        100.0 * static_cast<double>(band->uncertain_voxels()) / std::max<std::size_t>(1, best.void_voxels()));
  if (ranking.size() > 1)
    std::printf("best of %zu directions: up %s (worst: %s, %.2f %%); ranking in %s\n", ranking.size(),
                best.label.c_str(), ranking.back().label.c_str(), ranking.back().retained_percent(),
                (out / "orientations.csv").c_str());
  std::printf("wrote %s (summary.json, drain_map.vti, drain_map.vdb) in %.1f s\n", o.out.c_str(), seconds);
  return 0;
}

}  // namespace

Command add_drain_map(CLI::App& app, const Context& ctx) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "drain-map", "where a part's powder stays and which build direction drains it, at part scale (no run)");
  cmd->add_option("--config", o->config, "scene config: the cell or array, the powder, [protocol] up")
      ->capture_default_str();
  cmd->add_option("--stl", o->stl, "a part (binary or ASCII STL, mm) instead of the config's [cell]");
  cmd->add_option("--out", o->out, "directory to write the map into")->required();
  cmd->add_option("--voxel", o->voxel, "voxel edge in d_p (0.125 to the wall thickness)")->capture_default_str();
  cmd->add_option("--orientations", o->orientations,
                  "build directions to rank: a number N (spread over the sphere) or a list such as \"[001],[111]\"");
  cmd->add_option("--rules", o->rules, "the measured rules (w_c and angle of repose against k_c)")
      ->capture_default_str();
  cmd->add_option("--extract", o->extract,
                  "x0,y0,z0,x1,y1,z1 (mm): write the part's solid in this box as an STL (--out FILE.stl) for a DEM "
                  "run, no map");
  cmd->add_flag("--band", o->band,
                "map the best direction again at the rule's clog and flow widths: the range, the expected value and "
                "the uncertain powder (three maps' time)");
  cmd->add_flag("--explain", o->explain, "say which rows of the rules were used and how they were measured");
  cmd->add_option("--threads", o->threads, "threads (default: all cores)");
  o->settings.add(*cmd, [](const config::Key& k) {
    return k.path() == "cell.cells" || k.path() == "material.cohesion_kJ_per_m3" || k.path() == "protocol.up";
  });
  return {cmd, [o, prov = ctx.provenance] { return drain_map(*o, prov); }};
}

}  // namespace tpms::cli
