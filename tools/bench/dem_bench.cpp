// The DEM engine's side of tools/bench/vs_liggghts.sh.
//   dem_bench bed --out FILE [--count 45000] [--steps 60000]
//       builds the benchmark bed: spheres of the paper's material (PHYSICS.md §1) settled under
//       gravity in a 30 d_p × 30 d_p box with walls (floor and four sides, open top), written
//       as a LIGGGHTS data file that both codes read.
//   dem_bench run --data FILE [--kc J/m3] [--threads N] [--steps 2000] [--sjkr-kernel]
//                 [--precision double|mixed]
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
//   dem_bench machine [--threads N] [--megabytes M]
//       the machine's limits on N threads, for the roofline of docs/BENCHMARKS.md: memory
//       bandwidth (a read sweep, a copy and a triad over arrays of M MB each, far beyond the
//       caches; the best of 5 passes) and peak arithmetic in double and in single precision
//       (independent chains of a multiply and a separate add, as the contact law is compiled
//       without fused multiply-adds; and with them, the core's peak).
#include <omp.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <type_traits>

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

int run_bed(const std::string& path, double kc, int threads, int steps, bool sjkr_kernel, Precision precision) {
  const LammpsData data = read_lammps_data(path);
  SimulationConfig config;
  config.material = paper_material(kc);
  config.threads = threads;
  config.precision = precision;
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


// Peak arithmetic: 24 independent chains of 512-bit vectors (16 doubles or floats each where the
// core has AVX-512; split into narrower ones elsewhere), each step a multiply and an add (2
// flops a number), kPeakSteps steps. The _fma forms let the compiler fuse them, as the
// contact law is not built to (its file has -ffp-contract=off).
constexpr long kPeakSteps = 20'000'000;
constexpr int kChains = 24;                                     // beyond what latency × throughput keeps in flight
constexpr double kPeakFlops = 2.0 * kChains * 16 * kPeakSteps;  // single precision; double: half
// One peak function: NAME over vectors V, CONTRACT the fp-contract setting, the chains' loop
// written out in each clone (a shared function would be compiled for the baseline instruction
// set only).
#define TPMS_PEAK(NAME, V, CONTRACT)                                                                               \
  __attribute__((target_clones("avx512f", "avx2", "default"), optimize("fp-contract=" CONTRACT), noinline)) double \
  NAME() {                                                                                                         \
    using E = std::remove_reference_t<decltype(V{}[0])>;                                                           \
    V a[kChains];                                                                                                  \
    for (int k = 0; k < kChains; ++k) a[k] = V{} + static_cast<E>(1.0 + k * 1e-7);                                 \
    for (long i = 0; i < kPeakSteps; ++i) {                                                                        \
      _Pragma("GCC unroll 24") for (int k = 0; k < kChains; ++k) a[k] =                                            \
          a[k] * static_cast<E>(0.9999999) + static_cast<E>(1e-9);                                                 \
    }                                                                                                              \
    double s = 0.0;                                                                                                \
    for (int k = 0; k < kChains; ++k)                                                                              \
      for (int l = 0; l < static_cast<int>(sizeof(V) / sizeof(E)); ++l) s += a[k][l];                              \
    return s;                                                                                                      \
  }
typedef double Doubles8 __attribute__((vector_size(64)));
typedef float Floats16 __attribute__((vector_size(64)));
TPMS_PEAK(peak_double, Doubles8, "off")
TPMS_PEAK(peak_float, Floats16, "off")
TPMS_PEAK(peak_double_fma, Doubles8, "fast")
TPMS_PEAK(peak_float_fma, Floats16, "fast")
#undef TPMS_PEAK

// Memory bandwidth on `threads` threads, each on its own slice of arrays of `bytes` bytes,
// first touched by the thread that sweeps it (its pages local to it). The best of 5 passes of
// each kernel; bytes counted as STREAM does (read + written, no write-allocate).
int time_machine(int threads, double megabytes) {
  const std::size_t n = static_cast<std::size_t>(megabytes * 1e6 / sizeof(double));
  if (n < (1u << 20)) throw Error("--megabytes " + std::to_string(megabytes) + " is not allowed (allowed: at least 8)");
  std::vector<double> a(n), b(n), c(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) a[i] = 1.0, b[i] = 2.0, c[i] = 0.0;
  const auto best = [&](auto&& kernel) {
    double fastest = 1e300;
    for (int pass = 0; pass < 5; ++pass) {
      const auto t0 = std::chrono::steady_clock::now();
      kernel();
      fastest = std::min(fastest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return fastest;
  };
  double sum = 0.0;
  const double read_s = best([&] {
    double s = 0.0;
#pragma omp parallel for simd num_threads(threads) schedule(static) reduction(+ : s)
    for (std::size_t i = 0; i < n; ++i) s += a[i];
    sum += s;
  });
  const double copy_s = best([&] {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::size_t i = 0; i < n; ++i) c[i] = a[i];
  });
  const double triad_s = best([&] {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::size_t i = 0; i < n; ++i) c[i] = a[i] + 3.0 * b[i];
  });
  const double bytes = static_cast<double>(n * sizeof(double));
  std::printf("threads %d array_MB %.0f read_GB_per_s %.2f copy_GB_per_s %.2f triad_GB_per_s %.2f", threads,
              bytes / 1e6, bytes / read_s / 1e9, 2 * bytes / copy_s / 1e9, 3 * bytes / triad_s / 1e9);
  const auto flops = [&](auto&& kernel, double per_call) {
    double fastest = 1e300, x = 0.0;
    for (int pass = 0; pass < 3; ++pass) {
      const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(threads) reduction(+ : x)
      x += kernel();
      fastest = std::min(fastest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    sum += x;
    return per_call * threads / fastest / 1e9;
  };
  std::printf(" double_GFLOP_per_s %.1f float_GFLOP_per_s %.1f double_fma_GFLOP_per_s %.1f float_fma_GFLOP_per_s %.1f",
              flops(peak_double, kPeakFlops / 2), flops(peak_float, kPeakFlops), flops(peak_double_fma, kPeakFlops / 2),
              flops(peak_float_fma, kPeakFlops));
  std::printf(" checksum %.3g\n", sum);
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
  std::string precision = "double";
  run->add_option("--precision", precision, "double or mixed (the pair kernel's arithmetic)");
  auto* ck = app.add_subcommand("checkpoint", "time a run continued from its checkpoint");
  ck->add_option("--file", data, "checkpoint.bin of a run")->required();
  ck->add_option("--threads", threads, "OpenMP threads");
  ck->add_option("--steps", steps, "steps to time");
  auto* cores = app.add_subcommand("cores", "time the same arithmetic on each of N threads");
  cores->add_option("--threads", threads, "OpenMP threads");
  double megabytes = 1024;
  auto* machine = app.add_subcommand("machine", "the machine's memory bandwidth and peak arithmetic on N threads");
  machine->add_option("--threads", threads, "OpenMP threads");
  machine->add_option("--megabytes", megabytes, "size of each of the three arrays (MB)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (*bed) return make_bed(out, count, bed_steps);
    if (*cores) return time_cores(threads);
    if (*machine) return time_machine(threads, megabytes);
    if (*ck) return run_checkpoint(data, threads, steps);
    return run_bed(data, kc, threads, steps, sjkr, parse_precision(precision));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem_bench: %s\n", e.what());
    return 1;
  }
}
