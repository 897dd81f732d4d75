// The DEM engine's side of tools/bench/vs_liggghts.sh.
//   dem_bench bed --out FILE [--count 45000] [--steps 60000]
//       builds the benchmark bed: spheres of the paper's material (PHYSICS.md §1) settled under
//       gravity in a 30 d_p × 30 d_p box with walls (floor and four sides, open top), written
//       as a LIGGGHTS data file that both codes read.
//   dem_bench run --data FILE [--kc J/m3] [--threads N] [--steps 2000] [--sjkr-kernel]
//       runs the bed with the identical contact law and prints particle-steps per second of
//       the time loop (set-up excluded, as LIGGGHTS' "Loop time").
//   dem_bench checkpoint --file run/checkpoint.bin [--threads N] [--steps 2000]
//       continues a run from its checkpoint (frozen-particle walls only: the scene's SDF is
//       not rebuilt) for the given steps and prints where the time went: integration,
//       neighbour rebuilds (and how many), force kernel; mobile particle-steps per second.
//   dem_bench cores [--threads N]
//       each of N threads does the same fixed arithmetic (vector multiply-adds, no memory
//       traffic) and the seconds are printed: what the machine's cores deliver together at
//       that moment, the ceiling for any code's thread scaling there.
#include <omp.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>

#include "common/error.hpp"
#include "dem/plane_wall.hpp"
#include "dem/simulation.hpp"
#include "liggghts/data_file.hpp"

namespace {

using namespace tpms;
using namespace tpms::dem;
using namespace tpms::liggghts;

constexpr double kRadius = 22.5e-6;
constexpr double kSide = 30 * 2 * kRadius;  // box footprint, PHYSICS.md §1 d_p units
constexpr double kTop = 80 * 2 * kRadius;   // LIGGGHTS' domain top (open: no wall there)

std::vector<std::shared_ptr<const WallField>> box_walls() {
  return {std::make_shared<PlaneWall>(Vec3(0, 0, 0), Vec3(0, 0, 1)),
          std::make_shared<PlaneWall>(Vec3(0, 0, 0), Vec3(1, 0, 0)),
          std::make_shared<PlaneWall>(Vec3(kSide, 0, 0), Vec3(-1, 0, 0)),
          std::make_shared<PlaneWall>(Vec3(0, 0, 0), Vec3(0, 1, 0)),
          std::make_shared<PlaneWall>(Vec3(0, kSide, 0), Vec3(0, -1, 0))};
}

int make_bed(const std::string& out, int count, int steps) {
  std::mt19937_64 rng(45000);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };
  const double d = 2 * kRadius, a = 1.1 * d;
  const int per_row = static_cast<int>((kSide - d) / a) + 1;
  std::vector<ParticleInit> init;
  for (int k = 0; static_cast<int>(init.size()) < count; ++k)
    for (int j = 0; j < per_row && static_cast<int>(init.size()) < count; ++j)
      for (int i = 0; i < per_row && static_cast<int>(init.size()) < count; ++i) {
        ParticleInit p{static_cast<std::int64_t>(init.size()) + 1,
                       Vec3(kRadius + 0.05 * d + i * a, kRadius + 0.05 * d + j * a, kRadius + 0.05 * d + k * a),
                       kRadius};
        p.x += 0.02 * d * Vec3(u(), u(), u());
        p.v = 0.05 * Vec3(u(), u(), u());
        init.push_back(p);
      }
  SimulationConfig config;
  Simulation sim(init, config, box_walls());
  for (int done = 0; done < steps; done += 5000) {
    sim.step(std::min(5000, steps - done));
    double top = 0;
    for (const Vec3& x : sim.particles().x) top = std::max(top, x.z());
    std::fprintf(stderr, "settling: %6.1f ms, kinetic energy per particle %.3e J, top %.1f d_p\n", sim.time() * 1e3,
                 sim.kinetic_energy() / count, top / d);
  }
  LammpsData data;
  data.density = config.material.density;
  data.box_lo = Vec3(0, 0, 0);
  data.box_hi = Vec3(kSide, kSide, kTop);
  const Snapshot s = sim.snapshot();
  for (std::size_t k = 0; k < s.id.size(); ++k) {
    if (s.x[k].z() > kTop) throw Error("a bed particle is above the benchmark box top");
    data.particles.push_back({s.id[k], s.x[k], s.radius[k], false, s.v[k], s.omega[k]});
  }
  write_lammps_data(out, data, "benchmark bed, tools/bench/dem_bench bed");
  std::printf("bed: %zu particles written to %s\n", data.particles.size(), out.c_str());
  return 0;
}

int run_bed(const std::string& path, double kc, int threads, int steps, bool sjkr_kernel) {
  const LammpsData data = read_lammps_data(path);
  SimulationConfig config;
  config.material = paper_material(kc);
  config.threads = threads;
  // k_c = 0 normally picks the cohesion-free kernel; a tiny k_c forces the SJKR kernel with a
  // force far below the last bit of any contact force (the same trajectory), to measure what
  // computing an absent effect would cost. Not smaller: subnormal numbers are slow.
  if (sjkr_kernel && kc == 0) config.material.cohesion_energy_density = 1e-200;
  Simulation sim(data.particles, config, box_walls());
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  sim.step(steps);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const double rate = static_cast<double>(data.particles.size()) * steps / seconds;
  const StepTimes& t = sim.step_times();
  std::printf(
      "particles %zu steps %d threads %d seconds %.4f cpu_seconds %.4f particle_steps_per_s %.6e "
      "rebuilds %lld pairs %zu integration_s %.4f rebuilds_s %.4f forces_s %.4f kernel '%s'\n",
      data.particles.size(), steps, threads, seconds, cpu_seconds, rate,
      static_cast<long long>(sim.neighbor_rebuilds()), sim.pair_count(), t.integration, t.rebuilds, t.forces,
      sim.kernel_name().c_str());
  return 0;
}

int run_checkpoint(const std::string& path, int threads, int steps) {
  Simulation sim = Simulation::restore(path, {}, threads);
  const std::int64_t mobile = sim.present_mobile_count(), rebuilds = sim.neighbor_rebuilds();
  const std::size_t pairs = sim.pair_count(), crossing = sim.pairs().shares.size();
  std::size_t touching = 0, sliding = 0;
  for (const Contact& c : sim.contacts()) {
    ++touching;
    const Vec3 ft = c.force - c.normal_force * c.normal;
    if (ft.norm() >= 0.999999 * sim.config().material.friction * std::abs(c.normal_force)) ++sliding;
  }
  std::printf("touching %zu sliding %zu\n", touching, sliding);
  const auto t0 = std::chrono::steady_clock::now();
  sim.step(steps);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const StepTimes& t = sim.step_times();
  std::printf(
      "mobile %lld total %zu pairs %zu crossing %zu steps %d threads %d seconds %.4f particle_steps_per_s %.6e "
      "rebuilds %lld integration_s %.4f rebuilds_s %.4f forces_s %.4f kernel '%s'\n",
      static_cast<long long>(mobile), sim.particles().size(), pairs, crossing, steps, threads, seconds,
      static_cast<double>(mobile) * steps / seconds, static_cast<long long>(sim.neighbor_rebuilds() - rebuilds),
      t.integration, t.rebuilds, t.forces, sim.kernel_name().c_str());
  return 0;
}

// Sixteen independent multiply-add chains (vectorised), so the loop is bound by the core's
// arithmetic throughput, as the contact law's lanes are.
__attribute__((target_clones("avx512f", "avx2", "default"))) double arithmetic(long n) {
  double a[16];
  for (int k = 0; k < 16; ++k) a[k] = 1.0 + k * 1e-9;
  for (long i = 0; i < n; ++i)
    for (int k = 0; k < 16; ++k) a[k] = a[k] * 0.9999999 + 1e-9;
  double sum = 0;
  for (double v : a) sum += v;
  return sum;
}

int time_cores(int threads) {
  constexpr long kIterations = 200'000'000;
  double sum = 0;
  const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(threads) reduction(+ : sum)
  sum += arithmetic(kIterations);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("threads %d seconds %.4f checksum %.6f\n", threads, seconds, sum / threads);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"DEM engine benchmark driver (tools/bench/vs_liggghts.sh)"};
  app.require_subcommand(1);
  std::string out, data;
  int count = 45000, bed_steps = 60000, threads = 1, steps = 2000;
  double kc = 0;
  bool sjkr = false;
  auto* bed = app.add_subcommand("bed", "build the settled bed");
  bed->add_option("--out", out, "data file to write")->required();
  bed->add_option("--count", count, "number of spheres");
  bed->add_option("--steps", bed_steps, "settling steps of 1 us");
  auto* run = app.add_subcommand("run", "time the engine on a bed");
  run->add_option("--data", data, "bed data file")->required();
  run->add_option("--kc", kc, "cohesion energy density (J/m^3)");
  run->add_option("--threads", threads, "OpenMP threads");
  run->add_option("--steps", steps, "steps to time");
  run->add_flag("--sjkr-kernel", sjkr, "use the SJKR kernel even at k_c = 0");
  auto* ck = app.add_subcommand("checkpoint", "time a run continued from its checkpoint");
  ck->add_option("--file", data, "checkpoint.bin of a run")->required();
  ck->add_option("--threads", threads, "OpenMP threads");
  ck->add_option("--steps", steps, "steps to time");
  auto* cores = app.add_subcommand("cores", "time the same arithmetic on each of N threads");
  cores->add_option("--threads", threads, "OpenMP threads");
  CLI11_PARSE(app, argc, argv);
  try {
    if (*bed) return make_bed(out, count, bed_steps);
    if (*cores) return time_cores(threads);
    if (*ck) return run_checkpoint(data, threads, steps);
    return run_bed(data, kc, threads, steps, sjkr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem_bench: %s\n", e.what());
    return 1;
  }
}
