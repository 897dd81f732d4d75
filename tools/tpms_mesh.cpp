// tpms_mesh: build a TPMS shell as a watertight STL (and an SDF grid), or report its measures.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli_main.hpp"
#include "common/error.hpp"
#include "common/output_file.hpp"
#include "common/units.hpp"
#include "surface/shell_mesher.hpp"
#include "surface/shell_sdf.hpp"
#include "surface/shell_spec.hpp"
#include "surface/shell_thickness.hpp"
#include "surface/stl.hpp"
#include "surface/surface_samples.hpp"
#include "surface/volume_fractions.hpp"

namespace fs = std::filesystem;
using namespace tpms;
using namespace tpms::surface;

namespace {

struct Options {
  std::string type = "iwp";
  std::string cell_size = "4.5mm";
  std::string thickness = "180um";
  std::string shell = "levelset";
  std::string calibration;
  std::string cells = "1x1x1";
  std::string resolution;  // default: a third of the thickness
  std::string voxel = "15um";
  std::string band = "30um";
  std::string out;
  std::optional<std::string> vdb;
};

void add_shell_options(CLI::App& cmd, Options& o) {
  cmd.add_option("--type", o.type, "schwarz_p (alias p), gyroid, diamond, iwp, frd, i2y")->capture_default_str();
  cmd.add_option("--cell-size", o.cell_size, "cell edge L (mm unless suffixed: m, mm, um)")->capture_default_str();
  cmd.add_option("--thickness", o.thickness, "shell thickness t, 0 < t <= L/6")->capture_default_str();
  cmd.add_option("--shell", o.shell, "levelset (the paper's band) or distance (uniform)")->capture_default_str();
  cmd.add_option("--calibration", o.calibration,
                 "levelset only: paper (schwarz_p, gyroid; default there) or mean-thickness "
                 "(default for the others)");
  cmd.add_option("--cells", o.cells, "array of cells NxMxK")->capture_default_str();
  cmd.add_option("--resolution", o.resolution,
                 "mesh facet size bound (default: thickness/3, 60 um for the paper's shell)");
  cmd.add_option("--voxel", o.voxel, "SDF voxel size")->capture_default_str();
  cmd.add_option("--band", o.band, "SDF narrow-band half width")->capture_default_str();
}

ShellSpec to_spec(const Options& o) {
  ShellSpec spec;
  spec.type = parse_type(o.type);
  spec.cell_size = parse_length(o.cell_size, "--cell-size");
  spec.thickness = parse_length(o.thickness, "--thickness");
  spec.kind = parse_shell_kind(o.shell);
  if (!o.calibration.empty()) spec.calibration = parse_calibration(o.calibration);
  spec.cells = parse_cells(o.cells);
  validate(spec);
  return spec;
}

MeshOptions to_mesh_options(const Options& o, const ShellSpec& spec) {
  MeshOptions m = default_mesh_options(spec.thickness);
  if (!o.resolution.empty()) m.facet_size = parse_length(o.resolution, "--resolution");
  if (!(m.facet_size > 0.0) || m.facet_size > spec.cell_size / 8.0) {
    throw Error("--resolution " + o.resolution + " is not allowed (allowed: 0 < r <= L/8)");
  }
  return m;
}

void check_sdf_sizes(double voxel, double band, const Options& o, const ShellSpec& spec) {
  if (!(voxel > 0.0) || voxel > spec.cell_size / 16.0) {
    throw Error("--voxel " + o.voxel + " is not allowed (allowed: 0 < voxel <= L/16)");
  }
  if (!(band >= voxel) || band > spec.cell_size / 4.0) {
    throw Error("--band " + o.band + " is not allowed (allowed: voxel <= band <= L/4)");
  }
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void print_levels(const Shell& shell) {
  if (shell.kind() != ShellKind::LevelSet) return;
  std::printf("C2 = %.4f\nC3 = %.4f\n", shell.c2(), shell.c3());
}

int run_build(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  const ShellSpec spec = to_spec(o);
  const MeshOptions mesh_options = to_mesh_options(o, spec);
  const fs::path stl_path = o.out.empty() ? fs::path(std::string(type_name(spec.type)) + ".stl") : fs::path(o.out);
  std::optional<fs::path> vdb_path;
  double voxel = 0, band = 0;
  if (o.vdb) {
    vdb_path = o.vdb->empty() ? fs::path(stl_path).replace_extension(".vdb") : fs::path(*o.vdb);
    voxel = parse_length(o.voxel, "--voxel");
    band = parse_length(o.band, "--band");
    check_sdf_sizes(voxel, band, o, spec);
    check_writable(*vdb_path);
  }
  check_writable(stl_path);

  std::fprintf(stderr, "tpms_mesh: %s\n", describe(spec).c_str());
  const Shell shell = make_shell(spec);
  print_levels(shell);
  const TriangleMesh mesh = mesh_shell(shell, clip_box(spec), mesh_options, [&](const char* stage) {
    std::fprintf(stderr, "tpms_mesh: %s (%.1f s)\n", stage, seconds_since(start));
  });
  write_binary_stl(stl_path, mesh, "tpms_mesh " + describe(spec));
  std::printf(
      "wrote %s: %zu triangles, %zu vertices, %d part(s), volume %.6g mm^3, "
      "area %.6g mm^2\n",
      stl_path.c_str(), mesh.triangles.size(), mesh.vertices.size(), mesh.connected_parts(), mesh.volume() * 1e9,
      mesh.area() * 1e6);
  if (vdb_path) {
    std::fprintf(stderr, "tpms_mesh: building SDF grid (%.1f s)\n", seconds_since(start));
    ShellSdfOptions sdf;
    sdf.voxel = voxel;
    sdf.half_width = band;
    RefinementStats refined;
    const SdfGrid grid = shell_sdf(mesh, shell, clip_box(spec), sdf, &refined);
    grid.write(*vdb_path, describe(spec));
    std::printf(
        "wrote %s: voxel %.4g um, band +-%.4g um, %zu active voxels, %.1f MiB "
        "(mesh refined %d level(s), %zu edges split)\n",
        vdb_path->c_str(), voxel * 1e6, band * 1e6, grid.active_voxels(), grid.memory_bytes() / 1048576.0,
        refined.levels, refined.split_edges);
  }
  std::printf("time %.2f s\n", seconds_since(start));
  return 0;
}

int run_info(const Options& o) {
  const ShellSpec spec = to_spec(o);
  const MeshOptions mesh_options = to_mesh_options(o, spec);
  const double voxel = parse_length(o.voxel, "--voxel");
  const double band = parse_length(o.band, "--band");
  check_sdf_sizes(voxel, band, o, spec);
  const Shell shell = make_shell(spec);
  const Box box = clip_box(spec);
  std::printf("shell: %s\n", describe(spec).c_str());
  print_levels(shell);
  const double spacing = spec.cell_size / 64.0;
  const std::vector<SurfaceSample> samples = sample_surface(shell.tpms(), 0.0, box, spacing);
  const ThicknessStats t = thickness_stats(local_thickness(shell, samples), samples);
  std::printf("thickness min = %.4g um\nthickness mean = %.4g um\nthickness max = %.4g um\n", t.min * 1e6, t.mean * 1e6,
              t.max * 1e6);
  std::printf("thickness samples = %zu (requested %.4g um)\n", t.samples, spec.thickness * 1e6);
  const double area = total_area(samples);
  std::printf("surface area (f = 0 in the box) = %.5g mm^2\n", area * 1e6);
  const VolumeFractions v = volume_fractions(shell, box, 128, 1);
  std::printf(
      "volume fraction wall = %.4f\nvolume fraction side A (f < 0) = %.4f\n"
      "volume fraction side B (f > 0) = %.4f\n",
      v.wall, v.side_a, v.side_b);
  // The wall's boundary is about twice the surface, plus ~8 % for its cuts by the box faces.
  const double boundary = 2.16 * area;
  std::printf("mesh at resolution %.4g um: about %.0f triangles\n", mesh_options.facet_size * 1e6,
              expected_triangles(boundary, mesh_options));
  // Active voxels: the band on both sides of the boundary, plus the two stencil voxels.
  const double voxels = boundary * 2.0 * (band + 2.0 * voxel) / (voxel * voxel * voxel);
  std::printf("SDF grid at voxel %.4g um, band +-%.4g um: about %.3g active voxels (%.0f MiB)\n", voxel * 1e6,
              band * 1e6, voxels, voxels * 8.5 / 1048576.0);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tpms_mesh: TPMS shells as STL meshes and SDF grids"};
  app.set_version_flag("--version", std::string("tpms_mesh ") + TPMS_VERSION);
  app.require_subcommand(1);
  Options o;
  CLI::App* build = app.add_subcommand("build", "mesh the shell and write an STL (and --vdb)");
  add_shell_options(*build, o);
  build->add_option("--out", o.out, "STL path (default: <type>.stl)");
  build->add_option("--vdb", o.vdb, "also write an SDF grid (default path: the STL's, .vdb)")->expected(0, 1);
  CLI::App* info = app.add_subcommand("info", "levels, thickness, area, volume fractions, sizes");
  add_shell_options(*info, o);
  return run_command_line(app, argc, argv, "tpms_mesh", [&] { return build->parsed() ? run_build(o) : run_info(o); });
}
