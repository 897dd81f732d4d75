#include "dem/material.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "common/named_values.hpp"

namespace tpms::dem {

namespace {
constexpr std::array<NamedValue<CoulombCap>, 2> kCaps = {
    {{CoulombCap::Repulsive, "repulsive", "mu times the Hertz force with damping"},
     {CoulombCap::Net, "net", "mu times that force plus the SJKR cohesion"}}};
}  // namespace

std::string coulomb_cap_name(CoulombCap cap) { return name_of(kCaps, cap); }
CoulombCap parse_coulomb_cap(const std::string& name) { return value_named(kCaps, name, "Coulomb cap"); }

Material paper_material(double cohesion_energy_density) {
  return Material{2.11e6, 0.3, 7980.0, 0.5, 0.0, 0.64, cohesion_energy_density};
}

void validate(const Material& m) {
  auto bad = [](const std::string& what, double value, const std::string& rule) {
    throw Error("material " + what + " = " + std::to_string(value) + " is invalid: it must be " + rule);
  };
  if (!(m.youngs_modulus > 0.0)) bad("Young's modulus (Pa)", m.youngs_modulus, "> 0");
  if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5)) bad("Poisson ratio", m.poisson_ratio, "in (-1, 0.5)");
  if (!(m.density > 0.0)) bad("density (kg/m^3)", m.density, "> 0");
  if (!(m.friction >= 0.0)) bad("friction", m.friction, ">= 0");
  if (!(m.rolling_friction >= 0.0)) bad("rolling friction", m.rolling_friction, ">= 0");
  if (!(m.restitution > 0.0 && m.restitution <= 1.0)) bad("restitution", m.restitution, "in (0, 1]");
  if (!(m.cohesion_energy_density >= 0.0) || !std::isfinite(m.cohesion_energy_density))
    bad("cohesion energy density (J/m^3)", m.cohesion_energy_density, ">= 0");
}

}  // namespace tpms::dem
