#include "packing/law_relax.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "dem/settle.hpp"
#include "dem/still_energy.hpp"

namespace tpms::packing {
namespace {

dem::SimulationConfig law_config(const config::SceneConfig& c) {
  dem::SimulationConfig sc;
  sc.material = c.material;
  sc.time_step = c.run.time_step;
  sc.skin = c.run.skin;
  return sc;
}

std::vector<dem::ParticleInit> particles(const Bed& bed) {
  std::vector<dem::ParticleInit> init(bed.centres.size());
  for (std::size_t i = 0; i < init.size(); ++i)
    init[i] = {static_cast<std::int64_t>(i + 1), bed.centres[i], 0.5 * bed.diameters[i]};
  return init;
}

// Checks every 0.1 ms (a few contact times at the study's stiffness); at rest once the energy
// has stayed low for 1 ms, so that a bed still at its start is not taken for one at rest.
void run_to_rest(dem::Simulation& sim, const config::SceneConfig& c, const std::function<void(double)>& progress) {
  const double still = dem::still_energy_per_sphere(c.mean_sphere_mass(), c.diameter, dem::kGravity);
  const dem::SettleRule rule{
      .earliest = 1e-3, .check_every = 1e-4, .max_time = kLawRelaxMaxTime, .still = still, .energy_checks = 10};
  if (!dem::settle_to_rest(sim, rule, [&](double t) {
        if (progress) progress(t / kLawRelaxMaxTime);
      }))
    throw Error("bed.relax = \"" + config::bed_relax_name(c.relax) + "\": the bed did not come to rest within " +
                exact(kLawRelaxMaxTime) + " s (kinetic energy " + exact(sim.kinetic_energy()) +
                " J, at rest below " + exact(still * static_cast<double>(sim.present_mobile_count())) + " J)" +
                (c.relax == config::BedRelax::ContactLaw ? "; set bed.relax_time to stop it earlier" : ""));
}

// The axis of a unit direction along ±x, ±y or ±z.
int up_axis(const Vec3& up) {
  for (int d = 0; d < 3; ++d)
    if (std::abs(up[d]) == 1.0) return d;
  throw Error("a bed settles along an axis of its box, not along " + config::direction_text(up));
}

}  // namespace

LawRelaxed relax_with_contact_law(const Bed& bed, const surface::Box& box, const config::SceneConfig& c,
                                  const std::function<void(double)>& progress) {
  dem::SimulationConfig sc = law_config(c);
  sc.gravity = Vec3::Zero();
  sc.periodic = dem::PeriodicBox{{true, true, true}, box.lo, box.hi};
  const std::vector<dem::ParticleInit> init = particles(bed);
  dem::Simulation sim(init, sc);
  if (c.relax_time > 0.0) {
    const auto steps = static_cast<std::int64_t>(std::llround(c.relax_time / c.run.time_step));
    for (std::int64_t done = 0; done < steps;) {
      const std::int64_t n = std::min<std::int64_t>(1000, steps - done);
      sim.step(n);
      done += n;
      if (progress) progress(static_cast<double>(done) / static_cast<double>(steps));
    }
  } else {
    run_to_rest(sim, c, progress);
  }
  LawRelaxed out;
  out.steps = sim.step_count();
  out.centres.resize(init.size());
  out.v.assign(init.size(), Vec3::Zero());
  out.omega.assign(init.size(), Vec3::Zero());
  const dem::Snapshot s = sim.snapshot();
  for (std::size_t k = 0; k < s.id.size(); ++k) {
    const auto i = static_cast<std::size_t>(s.id[k] - 1);
    out.centres[i] = s.x[k];
    if (c.relax_time > 0.0) out.v[i] = s.v[k], out.omega[i] = s.omega[k];
  }
  return out;
}

surface::Box settling_box(const surface::Box& box, const Vec3& up, double largest_diameter, double packing_fraction) {
  const int a = up_axis(up);
  const double below = 3.0 * largest_diameter;
  // A bed cannot settle denser than random close packing (0.64): room for that compaction, and
  // at least 5 % of the height.
  const double above = std::max(0.05, 0.64 / packing_fraction - 1.0) * box.size()[a] + 3.0 * largest_diameter;
  surface::Box tall = box;
  if (up[a] > 0.0) {
    tall.lo[a] -= below, tall.hi[a] += above;
  } else {
    tall.lo[a] -= above, tall.hi[a] += below;
  }
  return tall;
}

dem::Simulation settle_under_gravity(const Bed& tall_bed, const surface::Box& tall, const config::SceneConfig& c,
                                     const std::function<void(double)>& progress) {
  const Vec3& up = c.protocol.up;
  const int a = up_axis(up);
  const Vec3 g = Vec3::Zero() - dem::kGravity * up;  // 0 − 0: no −0 components
  dem::SimulationConfig sc = law_config(c);
  sc.gravity = Vec3::Zero();  // switched on below
  sc.periodic = dem::PeriodicBox{{a != 0, a != 1, a != 2}, tall.lo, tall.hi};
  std::vector<dem::ParticleInit> init = particles(tall_bed);
  const double bottom = up[a] > 0.0 ? tall.lo[a] : -tall.hi[a];
  for (dem::ParticleInit& p : init) p.frozen = up[a] * p.x[a] < bottom + tall_bed.largest_diameter;
  dem::Simulation sim(init, sc);
  const auto report = [&](double t) {
    if (progress) progress(t / kLawRelaxMaxTime);
  };
  // Gravity switched on smoothly, g (1 − cos(π t/T))/2 over T = kGravityRamp, and the bed
  // quenched (every velocity and spin set to zero; the forces of the step before, their damping
  // included, stay for the next half kick) whenever its kinetic energy, read every 10 steps, has
  // fallen since the last reading, until kGravityRamp + kQuenchAfter. That stops the bed's
  // slowest elastic mode (a period of a few ms at L = 30–100 d_p, set ringing as gravity loads
  // the column and as the FIRE bed's last overlaps, free at the column's top now, let go) at its
  // fastest, where the column stands at its equilibrium; the contacts' damping alone takes
  // ~0.1 s to calm it.
  const auto ramp = static_cast<std::int64_t>(std::llround(kGravityRamp / c.run.time_step));
  const auto quenched = static_cast<std::int64_t>(std::llround((kGravityRamp + kQuenchAfter) / c.run.time_step));
  double before = 0.0;
  for (std::int64_t done = 0; done < quenched; done += 10) {
    const double f = std::min(1.0, static_cast<double>(done) / static_cast<double>(ramp));
    sim.set_gravity(0.5 * (1.0 - std::cos(std::numbers::pi * f)) * g);
    sim.step(10);
    const double e = sim.kinetic_energy();
    if (e < before) sim.quench();
    before = e < before ? 0.0 : e;
    if (done % 1000 == 0) report(sim.time());
  }
  sim.set_gravity(g);
  run_to_rest(sim, c, report);
  return sim;
}

Bed settled_bed(const dem::Simulation& settled, const Bed& tall_bed, const surface::Box& box, const Vec3& up) {
  const int a = up_axis(up);
  const dem::Snapshot s = settled.snapshot();
  std::vector<Vec3> x(tall_bed.centres.size());
  for (std::size_t k = 0; k < s.id.size(); ++k)
    x[static_cast<std::size_t>(s.id[k] - 1)] = settled.config().periodic.wrapped(s.x[k]);
  // The surface: the height (along up) under which 98 % of the centres lie.
  std::vector<double> height(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) height[i] = up[a] * x[i][a];
  const auto at = height.begin() + static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(height.size()));
  std::nth_element(height.begin(), at, height.end());
  const double top = up[a] > 0.0 ? box.hi[a] : -box.lo[a];
  if (*at < top + tall_bed.largest_diameter)
    throw Error("bed.relax = \"gravity\": the settled bed's surface lies " +
                exact((*at - top) / tall_bed.diameter) + " d_p above the box's top face (needed: at least " +
                exact(tall_bed.largest_diameter / tall_bed.diameter) + " d_p)");
  Bed bed;
  bed.diameter = tall_bed.diameter;
  bed.largest_diameter = tall_bed.largest_diameter;
  double volume = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (box.contains(x[i])) {
      bed.centres.push_back(x[i]);
      bed.diameters.push_back(tall_bed.diameters[i]);
      volume += std::numbers::pi / 6.0 * std::pow(tall_bed.diameters[i], 3);
    }
  std::vector<double> radius(bed.diameters.size());
  for (std::size_t i = 0; i < radius.size(); ++i) radius[i] = 0.5 * bed.diameters[i];
  bed.stats = tall_bed.stats;
  bed.stats.count = bed.centres.size();
  bed.stats.packing_fraction = volume / box.volume();
  bed.stats.set(bed_contacts(bed.centres, radius, box, {a != 0, a != 1, a != 2}, bed.diameter));
  bed.stats.relax_steps = settled.step_count();
  return bed;
}

}  // namespace tpms::packing
