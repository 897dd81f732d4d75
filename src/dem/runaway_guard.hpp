#pragma once
// The runaway guard: the contact law only dissipates, so no particle can
// move faster than the energy the scene starts with allows. A particle much faster than that
// means energy is being made (a diverging run, a broken wall field), and the run is stopped
// with a message naming it instead of running on to NaN or, worse, to a plausible result.
#include <optional>

#include "dem/engine_state.hpp"
#include "dem/removal_box.hpp"

namespace tpms::dem {

// A particle faster than kRunawayFactor times the energy bound below stops the run.
inline constexpr double kRunawayFactor = 4.0;

// The fastest any particle could move from the state in s onwards: its squared speed grows
// at most by 2/m times the energy that can reach it, which is the largest of
//   the fastest start speed, squared,
//   gravity's work over the removal box's diagonal (infinite without a box, unless g = 0),
//   the Hertz energy 8/15 E* √R* δ^{5/2} stored in any one particle's contacts (overlaps
//     of the last force evaluation), and
//   SJKR's work pulling twelve contacts in to the overlap guard, 12 k_c π R* δ_max².
// A vibrating part (vibration.hpp) keeps putting energy in: gravity's work then takes g plus
// the part's peak acceleration, and the sum gains (2 u̇_max)², the most one impact on a wall
// moving at the part's peak speed u̇_max adds. That is a working bound, not a strict one (the
// contacts' dissipation, not the start, limits a vibrated bed), still far below a diverging run.
// A rotating part (rotation.hpp) is bounded the same way, with the inertial accelerations
// |Ω|²ρ + |Ω̇|ρ added to g and the wall speed 2|Ω|ρ as the kick, ρ = rotation_reach(s).
// Returns kRunawayFactor times the square root of their sum (m/s); infinity: no bound.
double runaway_speed(const EngineState& s);

// The farthest a point of the scene lies from the rotation centre (m): a corner of the
// removal box, or without one the farthest particle.
double rotation_reach(const EngineState& s);

}  // namespace tpms::dem
