// tpms_dem openings: the narrowest gap on each trapped sphere's widest way out, from the
// geometry alone (packing/openings.hpp, docs/OPENINGS.md): the share of the powder behind each width.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "commands.hpp"
#include "common/error.hpp"
#include "common/number_list.hpp"
#include "common/number_text.hpp"
#include "common/output_file.hpp"
#include "packing/openings.hpp"

namespace tpms::cli {
namespace {

int openings(const std::string& scene_path, double voxel, const std::string& widths, const std::string& out) {
  const std::vector<double> below =
      number_list(widths, "--widths list",
                  {.noun = "a width in particle diameters (a number > 0)", .min_open = true, .distinct = true});
  // At most half a diameter: two wall centres never share a voxel then (docs/OPENINGS.md).
  if (!(voxel > 0.0 && voxel <= 0.5))
    throw Error("--voxel " + exact(voxel) + " is not allowed (allowed: 0 < voxel <= 0.5 d_p)");
  const packing::Scene scene = packing::read_scene(scene_path);
  if (any_periodic(scene.config.shell.periodic))
    throw Error("openings does not take a periodic scene (cell.periodic = \"" +
                periodic_text(scene.config.shell.periodic) + "\"): its exits are the box's faces");
  const double d = scene.config.diameter;
  packing::OpeningsGrid grid;
  const auto started = std::chrono::steady_clock::now();
  const std::vector<double> width = packing::exit_widths(
      scene, voxel, &grid, [](const std::string& stage) { std::fprintf(stderr, "openings: %s\n", stage.c_str()); });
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
    std::printf("%g %.2f\n", w,
                percent(std::count_if(width.begin(), width.end(), [&](double x) { return x < w * d; })));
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

}  // namespace

Command add_openings(CLI::App& app, const Context&) {
  struct Options {
    std::string scene, out, widths = "1,2,3,5,10";
    double voxel = 0.25;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "openings", "the narrowest gap on each trapped sphere's way out, from the scene's geometry (no run)");
  cmd->add_option("--scene", o->scene, "scene file")->required();
  cmd->add_option("--voxel", o->voxel, "voxel edge in d_p (0 < voxel <= 0.5)")->capture_default_str();
  cmd->add_option("--widths", o->widths, "exit widths (d_p) to count the powder behind")->capture_default_str();
  cmd->add_option("--out", o->out, "CSV to write: each trapped sphere's exit width (d_p; inf: open)");
  return {cmd, [o] { return openings(o->scene, o->voxel, o->widths, o->out); }};
}

}  // namespace tpms::cli
