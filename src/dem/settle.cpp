#include "dem/settle.hpp"

#include <algorithm>
#include <cmath>

#include "dem/still_energy.hpp"

namespace tpms::dem {

bool settle_to_rest(Simulation& sim, const SettleRule& rule, const std::function<void(double)>& progress) {
  const auto steps = static_cast<std::int64_t>(std::ceil(rule.check_every / sim.config().time_step));
  double peak = 0.0;
  std::int64_t removed_before = sim.removed_count();
  int quiet_checks = 0, still_checks = 0;
  while (sim.time() < rule.max_time) {
    sim.step(steps);
    const double e = sim.kinetic_energy();
    peak = std::max(peak, e);
    const std::int64_t removed = sim.removed_count();
    quiet_checks = removed == removed_before ? quiet_checks + 1 : 0;
    removed_before = removed;
    const double n = static_cast<double>(sim.present_mobile_count());
    still_checks = e < kRestEnergyFraction * peak || e < n * rule.still ? still_checks + 1 : 0;
    if (progress) progress(sim.time());
    if (sim.time() >= rule.earliest && quiet_checks >= 2 && still_checks >= rule.energy_checks) return true;
  }
  return false;
}

}  // namespace tpms::dem
