#pragma once
// The time-step guard: Δt against the Rayleigh time of the softest (smallest) particle,
// T_R = π R √(ρ/G) / (0.1631 ν + 0.8766), G = E / (2(1+ν)).
// Above kRayleighErrorFraction·T_R the run is refused; above kRayleighWarnFraction·T_R it
// is allowed with a warning. The paper's Δt = 1 µs is 0.132 T_R (d_p = 45 µm, E = 2.11 MPa);
// 0.2 is the usual DEM bound (LIGGGHTS check/timestep/gran warns above it), and at 0.3 a
// 1 m/s impact is resolved by fewer than 7 steps, too few for the PHYSICS.md §2 restitution.
#include <string>

#include "dem/material.hpp"

namespace tpms::dem {

inline constexpr double kRayleighWarnFraction = 0.2;
inline constexpr double kRayleighErrorFraction = 0.3;

double rayleigh_time(const Material& material, double radius);

// Returns Δt / T_R and fills warning (empty when none); throws Error above the error fraction.
double check_time_step(double dt, const Material& material, double min_radius, std::string& warning);

}  // namespace tpms::dem
