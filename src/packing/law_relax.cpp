#include "packing/law_relax.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "dem/settle.hpp"
#include "dem/simulation.hpp"
#include "dem/still_energy.hpp"

namespace tpms::packing {

LawRelaxed relax_with_contact_law(const Bed& bed, const surface::Box& box, const config::SceneConfig& c,
                                  const std::function<void(double)>& progress) {
  dem::SimulationConfig sc;
  sc.material = c.material;
  sc.time_step = c.run.time_step;
  sc.skin = c.run.skin;
  sc.gravity = Vec3::Zero();
  sc.periodic = dem::PeriodicBox{{true, true, true}, box.lo, box.hi};
  std::vector<dem::ParticleInit> init(bed.centres.size());
  for (std::size_t i = 0; i < init.size(); ++i)
    init[i] = {static_cast<std::int64_t>(i + 1), bed.centres[i], 0.5 * bed.diameters[i]};
  dem::Simulation sim(init, sc);
  const double dt = c.run.time_step;
  if (c.relax_time > 0.0) {
    const auto steps = static_cast<std::int64_t>(std::llround(c.relax_time / dt));
    for (std::int64_t done = 0; done < steps;) {
      const std::int64_t n = std::min<std::int64_t>(1000, steps - done);
      sim.step(n);
      done += n;
      if (progress) progress(static_cast<double>(done) / static_cast<double>(steps));
    }
  } else {
    // Checks every 0.1 ms (a few contact times at the study's stiffness); at rest once the
    // energy has stayed low for 1 ms, so that a bed still at its start is not taken for one at rest.
    const double still = dem::still_energy_per_sphere(c.mean_sphere_mass(), c.diameter, dem::kGravity);
    const dem::SettleRule rule{
        .earliest = 1e-3, .check_every = 1e-4, .max_time = kLawRelaxMaxTime, .still = still, .energy_checks = 10};
    if (!dem::settle_to_rest(sim, rule, [&](double t) {
          if (progress) progress(t / kLawRelaxMaxTime);
        }))
      throw Error("bed.relax = \"contact_law\": the bed did not come to rest within " + exact(kLawRelaxMaxTime) +
                  " s (kinetic energy " + exact(sim.kinetic_energy()) + " J, at rest below " +
                  exact(still * static_cast<double>(init.size())) + " J); set bed.relax_time to stop it earlier");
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

}  // namespace tpms::packing
