#pragma once
// The material of every particle and wall, and the paper's values (SPEC §1). One material
// for particles and walls: the SDF wall and frozen particles take the particles' (SPEC §2).
namespace tpms::dem {

struct Material {
  double youngs_modulus;           // E (Pa)
  double poisson_ratio;            // ν
  double density;                  // ρ (kg/m³)
  double friction;                 // μ, sliding, particle–particle and particle–wall
  double rolling_friction;         // μ_r of the CDT model; 0 switches rolling friction off
  double restitution;              // e, 0 < e ≤ 1
  double cohesion_energy_density;  // k_c of SJKR (J/m³); 0 switches cohesion off
};

// SPEC §1: d_p = 45 µm 316L powder with E scaled down to 2.11 MPa.
Material paper_material(double cohesion_energy_density = 0.0);

// Throws Error naming the first parameter out of range.
void validate(const Material& material);

}  // namespace tpms::dem
