#include "sweep/sweep.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "common/output_file.hpp"
#include "common/units.hpp"
#include "evacuation/realizations.hpp"
#include "evacuation/retention_band.hpp"
#include "packing/scene.hpp"

namespace fs = std::filesystem;

namespace tpms::sweep {
namespace {

// The config of one type at one size (0: the config's own), the shell fitted where asked.
config::SceneConfig sized(const Request& r, surface::TpmsType t, double n, Plan& p) {
  config::SceneConfig c = n > 0.0 ? config::at_size(r.base, n) : r.base;
  c.shell.type = t;
  if (const double t_max = surface::max_thickness(c.shell.cell_size); r.fit_shell && c.shell.thickness > t_max) {
    if (t == r.types.front()) {
      char note[200];
      std::snprintf(note, sizeof note,
                    "sweep: L = %g d_p takes a shell of at most L/6 = %.4g d_p: its shell is that, not %.4g d_p",
                    c.shell.cell_size / c.diameter, t_max / c.diameter, c.shell.thickness / c.diameter);
      p.notes.push_back(note);
    }
    c.shell.thickness = t_max;
  }
  try {
    config::validate(c);
    config::check_bed_size(c);  // every point before the first is packed
  } catch (const Error& e) {
    throw Error((n > 0.0 ? "--sizes " + exact(n) + ": " : std::string()) + e.what());
  }
  return c;
}

}  // namespace

std::pair<std::string, config::SceneConfig> run_config(const fs::path& run) {
  return {evacuation::scene_of_run(run), config::read_scene_config(run / "config.toml")};
}

Plan plan(const Request& r) {
  if (r.types.empty() || r.kcs.empty()) throw Error("sweep needs at least one type and one k_c");
  Plan p;
  const std::vector<double> sizes = r.sizes_dp.empty() ? std::vector<double>{0.0} : r.sizes_dp;
  std::vector<std::optional<std::uint64_t>> seeds(r.seeds.begin(), r.seeds.end());
  if (seeds.empty()) seeds.push_back(std::nullopt);  // the config's seed, in no name
  for (const double n : sizes) {
    for (const surface::TpmsType t : r.types) {
      for (const std::optional<std::uint64_t> seed : seeds) {
        config::SceneConfig c = sized(r, t, n, p);
        if (seed) c.seed = *seed;
        const std::string name = std::string(surface::type_name(t)) + (n > 0.0 ? "_L" + exact(n) : "") +
                                 (seed ? "_seed" + std::to_string(*seed) : "");
        const std::string scene = (r.out / (name + ".h5")).string();
        if (!fs::exists(scene)) p.to_pack.push_back({scene, c});
        else if (!config::same_bed(packing::read_scene(scene).config, c))
          throw Error("sweep: '" + scene +
                      "' exists with another [cell] or [bed] (remove it and its runs, or "
                      "choose another --out)");
        for (const double kc : r.kcs) {
          Job j{scene,
                (r.out / (name + "_kc" + exact(kc))).string(),
                std::string(surface::type_name(t)),
                n > 0.0 ? n : c.shell.cell_size / c.diameter,
                kc,
                seed,
                c};
          j.config.material.cohesion_energy_density = joules_per_m3(kc);
          // As the run will read it back from <run>.toml (a vibration given by its peak
          // acceleration comes back as its amplitude), so that a second sweep compares like with like.
          j.config = config::parse_scene_config(config::to_toml(j.config), j.run + ".toml");
          const fs::path run(j.run);
          j.done = fs::exists(run / "summary.json");
          j.resume = evacuation::resumable(run);
          if (j.done || j.resume) {
            auto [scene_of_run, made] = run_config(run);
            made.run.checkpoint_every = j.config.run.checkpoint_every;
            std::error_code ec;
            if (fs::weakly_canonical(scene_of_run, ec) != fs::weakly_canonical(scene, ec) ||
                config::to_toml(made) != config::to_toml(j.config))
              throw Error("sweep: '" + j.run +
                          "' was made from another scene or with other settings than this sweep's "
                          "(remove it, or choose another --out)");
          }
          p.jobs.push_back(std::move(j));
        }
      }
    }
  }
  return p;
}

void prepare(const Plan& p) {
  for (const Job& j : p.jobs) {
    if (j.done || j.resume) continue;
    // A run of this sweep that died before its first checkpoint leaves a directory nothing can
    // continue: it goes. Anything else in the way is left alone (and evacuate refuses it).
    std::error_code ec;
    if (fs::exists(fs::path(j.run) / "config.toml", ec) && !evacuation::resumable(j.run) &&
        fs::weakly_canonical(run_config(j.run).first, ec) == fs::weakly_canonical(j.scene, ec))
      fs::remove_all(j.run, ec);
    write_text_atomically(j.run + ".toml", config::to_toml(j.config));
  }
}

int run(const std::vector<Job>& jobs, int at_once, const std::string& self,
        const std::function<void(const Job&)>& started) {
  std::size_t next = 0, running = 0;
  int failures = 0;
  std::vector<std::pair<pid_t, std::size_t>> children;
  while (next < jobs.size() || running > 0) {
    while (running < static_cast<std::size_t>(at_once) && next < jobs.size()) {
      const Job& j = jobs[next];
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
        execv(self.c_str(), argv.data());
        _exit(127);
      }
      children.push_back({pid, next});
      if (started) started(j);
      ++next, ++running;
    }
    int status = 0;
    const pid_t done = wait(&status);
    if (done < 0) break;
    --running;
    for (const auto& [pid, k] : children)
      if (pid == done && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
        ++failures;
        std::fprintf(stderr, "tpms_dem: sweep run %s failed (see %s.log)\n", jobs[k].run.c_str(), jobs[k].run.c_str());
      }
  }
  return failures;
}

namespace {

// A finished run's final retention, and its draws: an ensemble's realizations' (PHYSICS.md §11),
// else the one run's. Empty for an unfinished run.
struct Finals {
  double final = NAN, lo = NAN, hi = NAN;
  std::vector<double> draws;
};

Finals read_finals(const fs::path& run) {
  Finals f;
  std::ifstream summary(run / "summary.json");
  if (!summary) return f;
  const nlohmann::json s = nlohmann::json::parse(summary, nullptr, false);
  try {
    f.final = f.lo = f.hi = s.at("final_retention_percent").get<double>();
    f.draws = {f.final};
    if (s.contains("realization_final_retention_percent")) {
      f.draws = s.at("realization_final_retention_percent").get<std::vector<double>>();
      f.lo = s.at("final_retention_band_percent").at("min").get<double>();
      f.hi = s.at("final_retention_band_percent").at("max").get<double>();
    }
  } catch (const nlohmann::json::exception&) {
    throw Error("'" + (run / "summary.json").string() + "' is damaged (no final retention, or a broken band)");
  }
  return f;
}

}  // namespace

void write_tables(const fs::path& out, const std::vector<Job>& jobs) {
  std::vector<Finals> finals;
  for (const Job& j : jobs) finals.push_back(read_finals(j.run));
  write_file_atomically(out / "sweep.csv", [&](std::FILE* f) {
    std::fprintf(f,
                 "type,size_dp,kc_kJ_per_m3,seed,run_dir,final_retention_percent,realizations,final_min_percent,"
                 "final_max_percent\n");
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      const Job& j = jobs[k];
      const Finals& r = finals[k];
      const long long n = j.config.run.realizations;
      std::fprintf(f, "%s,%g,%g,%llu,%s,%.6f,%lld,%.6f,%.6f\n", j.type.c_str(), j.size_dp, j.kc,
                   static_cast<unsigned long long>(j.config.seed), j.run.c_str(), r.final, n, r.lo, r.hi);
      std::printf("%-10s L = %4g d_p  k_c = %5g kJ/m^3%s  final retention %.3f %%", j.type.c_str(), j.size_dp, j.kc,
                  j.seed ? (" seed " + std::to_string(*j.seed)).c_str() : "", r.final);
      if (n > 1) std::printf(" (%lld realizations: %.3f-%.3f %%)", n, r.lo, r.hi);
      std::printf("\n");
    }
  });
  // One row per point (type, size, k_c), in the order of its first job; its jobs are its seeds.
  std::vector<std::size_t> firsts;
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    std::size_t p = 0;
    while (p < firsts.size() && !(jobs[firsts[p]].type == jobs[k].type && jobs[firsts[p]].size_dp == jobs[k].size_dp &&
                                  jobs[firsts[p]].kc == jobs[k].kc))
      ++p;
    if (p == firsts.size()) firsts.push_back(k), members.emplace_back();
    members[p].push_back(k);
  }
  write_file_atomically(out / "sweep_band.csv", [&](std::FILE* f) {
    std::fprintf(f, "type,size_dp,kc_kJ_per_m3,draws,median_percent,q1_percent,q3_percent,min_percent,max_percent\n");
    for (std::size_t p = 0; p < firsts.size(); ++p) {
      std::vector<double> draws;
      bool unfinished = false;
      for (const std::size_t k : members[p]) {
        unfinished = unfinished || finals[k].draws.empty();
        draws.insert(draws.end(), finals[k].draws.begin(), finals[k].draws.end());
      }
      std::sort(draws.begin(), draws.end());
      if (unfinished) draws = {NAN};  // a point's band waits for all its runs
      const auto q = [&](double x) { return evacuation::quantile(draws, x); };
      const Job& j = jobs[firsts[p]];
      std::fprintf(f, "%s,%g,%g,%zu,%.6f,%.6f,%.6f,%.6f,%.6f\n", j.type.c_str(), j.size_dp, j.kc,
                   unfinished ? 0 : draws.size(), q(0.5), q(0.25), q(0.75), draws.front(), draws.back());
      if (!unfinished && draws.size() > 1)
        std::printf("%-10s L = %4g d_p  k_c = %5g kJ/m^3  %zu draws: median %.3f %%, range %.3f-%.3f %%\n",
                    j.type.c_str(), j.size_dp, j.kc, draws.size(), q(0.5), draws.front(), draws.back());
    }
  });
}

}  // namespace tpms::sweep
