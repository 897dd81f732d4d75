// tpms_dem: pack a bed and carve it with a TPMS shell (a scene), run the evacuation, sweep
// types × cohesion, export a scene to LIGGGHTS, import a LIGGGHTS data file as a scene or a
// LIGGGHTS run as a run directory, calibrate k_c, and check the cohesive contact law. Each
// subcommand is a file of its own beside this one; this file starts the program.
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "cli_main.hpp"
#include "commands.hpp"

namespace tpms::cli {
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
//   at every page boundary (the full-scale scene's force kernel 7 % faster; docs/archive/
//   BENCHMARKS_HISTORY.md, "What changed").
//   A GLIBC_TUNABLES that already names glibc.malloc.hugetlb is kept.
void set_runtime_environment(char** argv) {
  bool changed = false;
  if (std::getenv("OMP_WAIT_POLICY") == nullptr && std::getenv("GOMP_SPINCOUNT") == nullptr) {
    ::setenv("GOMP_SPINCOUNT", "10000", 1);
    changed = true;
  }
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables == nullptr || std::strstr(tunables, "glibc.malloc.hugetlb") == nullptr) {
    const std::string value = tunables == nullptr || *tunables == '\0'
                                  ? "glibc.malloc.hugetlb=1"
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

}  // namespace

std::string installed_data(const std::string& relative) {
  std::error_code ec;
  const std::filesystem::path bin = std::filesystem::canonical("/proc/self/exe", ec).parent_path();
  // The build tree (build/tools/tpms_dem) or an install (PREFIX/bin/tpms_dem).
  for (const std::string root : {"../../data/", "../share/tpms_evacuation/data/"})
    if (std::filesystem::exists(bin / (root + relative), ec))
      return std::filesystem::weakly_canonical(bin / (root + relative)).string();
  return "data/" + relative;
}

}  // namespace tpms::cli

int main(int argc, char** argv) {
  using namespace tpms::cli;
  set_runtime_environment(argv);
  CLI::App app{"tpms_dem: powder evacuation from TPMS cells (DEM)"};
  app.set_version_flag("--version", std::string("tpms_dem ") + TPMS_VERSION);
  app.require_subcommand(1);
  const Context ctx{provenance(argc, argv)};
  const std::vector<Command> commands = {
      add_pack(app, ctx),       add_evacuate(app, ctx),  add_sweep(app, ctx),      add_export(app, ctx),
      add_openings(app, ctx),   add_import(app, ctx),    add_import_run(app, ctx), add_contact_curve(app, ctx),
      add_rest_check(app, ctx), add_calibrate(app, ctx), add_drain_map(app, ctx)};
  return tpms::run_command_line(app, argc, argv, "tpms_dem", [&] {
    for (const Command& c : commands)
      if (c.app->parsed()) return c.run();
    return 2;
  });
}
