#pragma once
// The material of every particle and wall, and the paper's values (PHYSICS.md §1). One material
// for particles and walls: the SDF wall and frozen particles take the particles' (PHYSICS.md §2).
#include <numbers>
#include <string>

namespace tpms::dem {

// What the Coulomb cap of the tangential force, |F_t| <= mu |F_n|, takes as F_n when SJKR
// cohesion acts (PHYSICS.md §2). Repulsive: the Hertz force with its damping, the cohesion left
// out (LIGGGHTS 3.4.0-3.8.0 by default). Net: that force plus the attractive SJKR force
// (LIGGGHTS 3.0.3-3.3.1 always, 3.8.0 with `cohesion sjkr tangential_reduce on`), so a
// cohesive contact near its equilibrium holds almost no friction. The same without cohesion.
enum class CoulombCap { Repulsive, Net };
std::string coulomb_cap_name(CoulombCap cap);  // "repulsive" | "net"
// Throws Error naming the value and the valid ones.
CoulombCap parse_coulomb_cap(const std::string& name);

struct Material {
  double youngs_modulus;           // E (Pa)
  double poisson_ratio;            // ν
  double density;                  // ρ (kg/m³)
  double friction;                 // μ, sliding, particle–particle and particle–wall
  double rolling_friction;         // μ_r of the CDT model; 0 switches rolling friction off
  double restitution;              // e, 0 < e ≤ 1
  double cohesion_energy_density;  // k_c of SJKR (J/m³); 0 switches cohesion off
  CoulombCap coulomb_cap = CoulombCap::Repulsive;
};

// PHYSICS.md §1: d_p = 45 µm 316L powder with E scaled down to 2.11 MPa.
Material paper_material(double cohesion_energy_density = 0.0);

// Throws Error naming the first parameter out of range.
void validate(const Material& material);

// The mass of a sphere of diameter d (m) and density ρ (kg/m³): ρ π d³ / 6.
inline double sphere_mass(double density, double diameter) {
  return density * std::numbers::pi / 6.0 * diameter * diameter * diameter;
}

}  // namespace tpms::dem
