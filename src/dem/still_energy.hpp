#pragma once
// When a bed counts as still: its kinetic energy below kRestEnergyFraction of its peak so far, or
// below that of every sphere moving at kStillSpeedFraction of √(g d_p) (a bed that is still from
// the start never has much of a peak to compare with). The evacuation's rest rule
// (evacuation/rest_watch.hpp), settle_to_rest (settle.hpp: the calibration tests and the
// contact-law relaxation of the bed) use it.
namespace tpms::dem {

inline constexpr double kRestEnergyFraction = 1e-4;  // of the run's peak kinetic energy

// A sphere at 0.01 √(g d_p) covers 0.005 √(2L/d_p) d_p in the rest rule's stretch of
// t/√(2L/g) = 0.5: under a tenth of d_p in cells up to L = 200 d_p.
inline constexpr double kStillSpeedFraction = 0.01;

// ½ m (kStillSpeedFraction √(g d))²: m the bed's mean sphere mass, d its d_p.
inline double still_energy_per_sphere(double mass, double diameter, double gravity) {
  return 0.5 * mass * kStillSpeedFraction * kStillSpeedFraction * gravity * diameter;
}

}  // namespace tpms::dem
