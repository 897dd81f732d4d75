#include "evacuation/contact_curve.hpp"

#include <cmath>
#include <vector>

#include "dem/material.hpp"
#include "dem/simulation.hpp"
#include "evacuation/scales.hpp"

namespace tpms::evacuation {

ContactCurvePoint settle_cohesive_pair(const dem::Material& material, double diameter) {
  const double r = 0.5 * diameter;
  dem::SimulationConfig config;
  config.material = material;
  config.gravity = Vec3::Zero();
  config.threads = 1;
  // Just touching at rest; the damped oscillation about the balance dies out well within
  // 20 000 steps of 1 µs (the contact time is ~10 µs at the paper's E).
  dem::Simulation sim({{1, Vec3::Zero(), r}, {2, Vec3(2.0 * r - 1e-3 * r, 0.0, 0.0), r}}, config);
  sim.step(20000);
  const dem::Snapshot s = sim.snapshot();
  const double overlap = 2.0 * r - (s.x[0] - s.x[1]).norm();
  // The Hertz force at that overlap: the same spheres at rest with cohesion off.
  dem::SimulationConfig hertz = config;
  hertz.material.cohesion_energy_density = 0.0;
  const dem::Simulation at_rest({{1, s.x[0], r}, {2, s.x[1], r}}, hertz);
  const std::vector<dem::Contact> contacts = at_rest.contacts();
  const double force = contacts.empty() ? 0.0 : contacts.front().normal_force;
  const double weight = dem::sphere_mass(material.density, diameter) * dem::kGravity;
  return {overlap / diameter, force / weight};
}

}  // namespace tpms::evacuation
