#include "calibration/heap_test.hpp"

#include <chrono>
#include <cmath>

#include "calibration/scene_powder.hpp"
#include "common/error.hpp"
#include "common/number_text.hpp"
#include "dem/settle.hpp"
#include "dem/simulation.hpp"
#include "dem/still_energy.hpp"

namespace tpms::calibration {

HeapTestResult run_heap_test(const config::SceneConfig& c, double kc, std::uint64_t seed, const HeapTestOptions& o,
                             int threads, const std::function<void(double, double)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(o.base_radius_dp >= 4.0 && o.base_radius_dp <= 100.0))
    throw Error("heap test: base radius " + exact(o.base_radius_dp) + " d_p is not allowed (allowed: 4 to 100 d_p)");
  if (!(o.column_height >= 0.5 && o.column_height <= 4.0))
    throw Error("heap test: column height " + exact(o.column_height) +
                " base radii is not allowed (allowed: 0.5 to 4)");
  if (!(kc >= 0.0 && std::isfinite(kc)))
    throw Error("heap test: k_c = " + exact(kc / 1e3) + " kJ/m^3 is not allowed (allowed: >= 0)");
  const double d = c.diameter, d_max = c.largest_diameter();
  const double rb = o.base_radius_dp * d, h = o.column_height * rb;
  const double base = std::max(o.base_thickness_dp * d, d_max);

  const packing::Bed bed = scene_bed(c, {Vec3(-rb, -rb, -base), Vec3(rb, rb, h)}, seed);

  HeapTestResult result;
  std::vector<dem::ParticleInit> particles;
  for (std::size_t i = 0; i < bed.centres.size(); ++i) {
    const Vec3& x = bed.centres[i];
    if (std::hypot(x.x(), x.y()) > rb) continue;  // outside the cylinder
    const bool frozen = x.z() < 0.0;
    particles.push_back({static_cast<std::int64_t>(i) + 1, x, 0.5 * bed.diameters[i], frozen});
    ++(frozen ? result.base : result.column);
  }

  dem::SimulationConfig config = scene_engine(c, kc, threads);
  // Over the rim a sphere falls below the base and is gone.
  config.removal_box = dem::RemovalBox{Vec3(-3 * rb, -3 * rb, -base - 2 * d_max), Vec3(3 * rb, 3 * rb, h + 4 * rb)};
  dem::Simulation sim(particles, config);

  const double g = -config.gravity.z();
  const dem::SettleRule rule{.earliest = std::sqrt(2.0 * h / g),
                             .check_every = o.check_every,
                             .max_time = o.max_time,
                             .still = dem::still_energy_per_sphere(c.mean_sphere_mass(), d, g)};
  result.at_rest = dem::settle_to_rest(sim, rule, [&](double t) {
    if (progress) progress(t, o.max_time);
  });
  result.time = sim.time();
  const dem::Snapshot s = sim.snapshot();
  std::vector<Vec3> x;
  std::vector<double> r;
  for (std::size_t i = 0; i < s.id.size(); ++i)
    if (!s.frozen[i]) x.push_back(s.x[i]), r.push_back(s.radius[i]);
  result.angle = heap_angle(x, r, rb, d);
  result.stands = static_cast<double>(result.angle.spheres) > kStandingFraction * static_cast<double>(result.column);
  if (result.stands) result.angle.degrees = 90.0;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tpms::calibration
