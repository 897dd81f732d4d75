#include "calibration/poured_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>

#include "calibration/revolved_wall.hpp"
#include "calibration/scene_powder.hpp"
#include "common/error.hpp"
#include "common/number_text.hpp"
#include "dem/settle.hpp"
#include "dem/simulation.hpp"
#include "dem/still_energy.hpp"

namespace tpms::calibration {

void check_poured_options(const PouredTestOptions& o) {
  if (!(o.container_dp >= 8.0 && o.container_dp <= 200.0))
    throw Error("poured test: container " + exact(o.container_dp) + " d_p is not allowed (allowed: 8 to 200 d_p)");
  if (!(o.cloud_fraction >= 0.05 && o.cloud_fraction <= 0.45))
    throw Error("poured test: cloud packing fraction " + exact(o.cloud_fraction) +
                " is not allowed (allowed: 0.05 to 0.45, a cloud looser than any settled bed)");
  if (!(o.cloud_height >= 1.0 && o.cloud_height <= 10.0))
    throw Error("poured test: cloud height " + exact(o.cloud_height) +
                " container diameters is not allowed (allowed: 1 to 10)");
  if (!(o.max_time > 0.0 && o.max_time <= 10.0))
    throw Error("poured test: run time " + exact(o.max_time) + " s is not allowed (allowed: 0 < t <= 10 s)");
}

PouredTestResult run_poured_test(const config::SceneConfig& c, double kc, std::uint64_t seed,
                                 const PouredTestOptions& o, int threads,
                                 const std::function<void(std::size_t, std::int64_t)>& started,
                                 const std::function<void(double)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  check_poured_options(o);
  if (!(kc >= 0.0 && std::isfinite(kc)))
    throw Error("poured test: k_c = " + exact(kc / 1e3) + " kJ/m^3 is not allowed (allowed: >= 0)");
  const double d = c.diameter, d_max = c.largest_diameter();
  const double rc = 0.5 * o.container_dp * d, h = o.cloud_height * 2.0 * rc;

  const packing::Bed cloud = scene_bed(c, {Vec3(-rc, -rc, 0.0), Vec3(rc, rc, h)}, seed, o.cloud_fraction);
  // The container: the closed floor from the axis to the side, the side up to a container
  // diameter above the cloud.
  auto wall =
      std::make_shared<const RevolvedWall>(std::vector<std::array<double, 2>>{{0.0, 0.0}, {rc, 0.0}, {rc, h + 2 * rc}});
  const auto sampler = wall->sampler();
  std::vector<dem::ParticleInit> particles;
  for (std::size_t i = 0; i < cloud.centres.size(); ++i) {
    const Vec3& x = cloud.centres[i];
    const double r = 0.5 * cloud.diameters[i];
    if (std::hypot(x.x(), x.y()) > rc || sampler->sample(x).distance < r) continue;
    particles.push_back({static_cast<std::int64_t>(i) + 1, x, r, false});
  }
  PouredTestResult result;
  result.spheres = particles.size();

  dem::SimulationConfig config = scene_engine(c, kc, threads);
  config.removal_box = dem::RemovalBox{Vec3(-rc - 2 * d_max, -rc - 2 * d_max, -2 * d_max),
                                       Vec3(rc + 2 * d_max, rc + 2 * d_max, h + 2 * rc)};
  dem::Simulation sim(particles, config, {wall});
  const double g = -config.gravity.z(), fall = std::sqrt(2.0 * h / g);
  if (!(o.max_time >= 2.0 * fall))
    throw Error("poured test: run time " + exact(o.max_time) + " s is not allowed (allowed: at least twice the " +
                exact(std::round(fall * 1e4) / 1e4) + " s the cloud takes to fall)");
  if (started) started(result.spheres, static_cast<std::int64_t>(std::ceil(o.max_time / config.time_step)));

  // Three quiet checks in a row: a bed does not count as at rest on one sample that falls in a
  // trough of its settling.
  const dem::SettleRule rule{.earliest = fall,
                             .check_every = o.check_every,
                             .max_time = o.max_time,
                             .still = dem::still_energy_per_sphere(c.mean_sphere_mass(), d, g),
                             .energy_checks = 3};
  result.at_rest = dem::settle_to_rest(sim, rule, [&](double t) {
    if (progress) progress(t / o.max_time);
  });
  result.time = sim.time();

  if (sim.removed_count() > 0)
    throw Error("poured test: " + std::to_string(sim.removed_count()) +
                " spheres left the container (an engine guard: none may)");
  const dem::Snapshot s = sim.snapshot();
  std::vector<double> heights;
  for (std::size_t i = 0; i < s.id.size(); ++i) heights.push_back(s.x[i].z());
  if (heights.empty()) throw Error("poured test: no sphere stayed in the container");
  const auto at = heights.begin() + static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(heights.size() - 1));
  std::nth_element(heights.begin(), at, heights.end());
  const double surface = *at;
  result.bed_height_dp = surface / d;
  const double ri = rc - 3.0 * d_max, z_lo = 2.0 * d_max, z_hi = surface - 3.0 * d_max;
  if (!(z_hi - z_lo >= 4.0 * d_max))
    throw Error("poured test: the settled bed is " + exact(std::round(result.bed_height_dp * 10) / 10) +
                " d_p high, too low to measure its packing fraction 2 d_max above the floor and 3 d_max below its "
                "surface (allowed: a taller cloud, --cloud-height)");
  double volume = 0.0;
  for (std::size_t i = 0; i < s.id.size(); ++i) {
    const Vec3& x = s.x[i];
    if (std::hypot(x.x(), x.y()) < ri && x.z() > z_lo && x.z() < z_hi)
      volume += 4.0 / 3.0 * std::numbers::pi * std::pow(s.radius[i], 3);
  }
  result.packing_fraction = volume / (std::numbers::pi * ri * ri * (z_hi - z_lo));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tpms::calibration
