#pragma once
// A simulation run until its powder is at rest (the powder tests of PHYSICS.md §8, §10, the
// contact-law relaxation of the bed, §5.1), by the evacuation's energy rule (still_energy.hpp)
// at checks every check_every s: after at least `earliest` s, on `energy_checks` consecutive
// checks the kinetic energy is below kRestEnergyFraction of its peak so far or below `still`
// per present sphere, and no sphere was removed over the last two checks; or until max_time.
#include <functional>

#include "dem/simulation.hpp"

namespace tpms::dem {

struct SettleRule {
  double earliest = 0.0;     // s
  double check_every = 0.0;  // s
  double max_time = 0.0;     // s
  double still = 0.0;        // J per sphere
  int energy_checks = 1;
};

// True when at rest by max_time. progress(t) after every check.
bool settle_to_rest(Simulation& sim, const SettleRule& rule, const std::function<void(double)>& progress = {});

}  // namespace tpms::dem
