#pragma once
// The time-step guard: Δt against the Rayleigh time of the softest (smallest) particle,
// T_R = π R √(ρ/G) / (0.1631 ν + 0.8766), G = E / (2(1+ν)).
// Above kRayleighErrorFraction·T_R the run is refused; above kRayleighWarnFraction·T_R it
// is allowed with a warning. The paper's Δt = 1 µs is 0.132 T_R (d_p = 45 µm, E = 2.11 MPa);
// 0.2 is the usual DEM bound (LIGGGHTS check/timestep/gran warns above it), and at 0.3 a
// 1 m/s impact is resolved by fewer than 7 steps, too few for the PHYSICS.md §2 restitution.
#include <string>

#include "dem/material.hpp"
#include "dem/rotation.hpp"
#include "dem/vibration.hpp"

namespace tpms::dem {

inline constexpr double kRayleighWarnFraction = 0.2;
inline constexpr double kRayleighErrorFraction = 0.3;

double rayleigh_time(const Material& material, double radius);

// Returns Δt / T_R and fills warning (empty when none); throws Error above the error fraction.
double check_time_step(double dt, const Material& material, double min_radius, std::string& warning);

// Δt against a vibration of the part (vibration.hpp), in two ways. Its fastest cycle (at the
// highest frequency) must span at least kMinStepsPerCycle steps: velocity Verlet follows a
// smooth forcing of angular frequency ω with a relative error of order (ωΔt)², 0.4 % at 100
// steps. And the Hertz contact of two of the smallest spheres meeting at twice the part's peak
// speed (a sphere the wall throws against another, or a wall coming at a sphere that moves
// against it) must last at least kMinStepsPerImpact steps. Below the warn levels the run goes
// on with a warning (filled in, else cleared); below the limits it is refused (Error).
inline constexpr double kMinStepsPerCycle = 100.0, kWarnStepsPerCycle = 200.0;
inline constexpr double kMinStepsPerImpact = 8.0, kWarnStepsPerImpact = 12.0;
void check_vibration(double dt, const Material& material, double min_radius, const Vibration& vibration,
                     std::string& warning);
// Δt against a rotation of the part (rotation.hpp), in the same two ways: every tilt ramp
// must span at least kMinStepsPerCycle steps (warned below kWarnStepsPerCycle), and the
// Hertz contact of two of the smallest spheres meeting at twice the fastest wall speed,
// 2 |Ω|max ρ (ρ: the farthest point of the scene from the centre), at least kMinStepsPerImpact
// (warned below kWarnStepsPerImpact).
void check_rotation(double dt, const Material& material, double min_radius, const Rotation& rotation, double reach,
                    std::string& warning);
// Hertz (1882): the undamped contact time 2.868 (m*² / (R* E*² v))^{1/5} of two equal spheres
// of radius R meeting at speed v (m* = m/2, R* = R/2).
double hertz_contact_time(const Material& material, double radius, double speed);

}  // namespace tpms::dem
