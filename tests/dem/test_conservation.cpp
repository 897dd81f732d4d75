// Conservation: without gravity the full contact law conserves linear and
// angular momentum to round-off; with e = 1 and no friction, energy (kinetic + Hertz elastic)
// drifts by less than 1e-4 over 10⁴ collisions in a box of plane walls, and a compressed
// elastic bed keeps it to 1e-5 over 10⁵ steps. Each in both precisions (docs/DESIGN.md "Precision").
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "dem/plane_wall.hpp"
#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; }

// A block of 1000 spheres with random velocities, every slot of the law on (friction,
// damping, SJKR, CDT): contacts form, stick and break; no gravity, no walls. Momentum is
// kept to double's round-off in both precisions (each pair's force is applied as ±f);
// angular momentum in mixed precision only to float's, the two torques and the force's
// moment being rounded apart.
void expect_momenta_kept(Precision precision, double angular_tolerance) {
  SimulationConfig config;
  config.precision = precision;
  config.gravity = Vec3::Zero();
  config.material = paper_material(35000);
  config.material.rolling_friction = 0.1;
  config.threads = 1;
  std::mt19937_64 rng(7);
  std::vector<ParticleInit> init;
  const double a = 1.01 * 2 * kRadius;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) {
        ParticleInit p{i * 100 + j * 10 + k, Vec3(i, j, k) * a, kRadius * (1 + 0.1 * uniform(rng))};
        p.v = 0.1 * Vec3(uniform(rng), uniform(rng), uniform(rng));
        p.omega = 1e3 * Vec3(uniform(rng), uniform(rng), uniform(rng));
        init.push_back(p);
      }
  Simulation sim(init, config);
  auto totals = [&](Vec3& momentum, Vec3& angular, double& scale_p, double& scale_l) {
    const Particles& p = sim.particles();
    momentum = angular = Vec3::Zero();
    scale_p = scale_l = 0;
    for (std::size_t i = 0; i < p.mobile_count(); ++i) {
      const Vec3 mv = p.mass[i] * p.v[i];
      momentum += mv;
      angular += p.x[i].cross(mv) + 0.4 * p.mass[i] * p.radius[i] * p.radius[i] * p.omega[i];
      scale_p += mv.norm();
      scale_l += p.x[i].norm() * mv.norm();
    }
  };
  Vec3 p0, l0, p1, l1;
  double sp, sl;
  totals(p0, l0, sp, sl);
  std::size_t max_contacts = 0;
  for (int k = 0; k < 20; ++k) {
    sim.step(100);
    max_contacts = std::max(max_contacts, sim.contacts().size());
  }
  totals(p1, l1, sp, sl);
  std::printf("%s: after 2000 steps (up to %zu contacts): |dP| / sum|p| = %.2e, |dL| / sum|x||p| = %.2e\n",
              precision_name(precision).c_str(), max_contacts, (p1 - p0).norm() / sp, (l1 - l0).norm() / sl);
  EXPECT_GT(max_contacts, 100u) << "the test needs contacts to mean anything";
  EXPECT_LT((p1 - p0).norm(), 1e-13 * sp);
  EXPECT_LT((l1 - l0).norm(), angular_tolerance * sl);
}

TEST(Conservation, MomentumAndAngularMomentumAreConservedToRoundOff) {
  expect_momenta_kept(Precision::Double, 1e-12);
  expect_momenta_kept(Precision::Mixed, 2e-9);  // measured 2.7e-10
}

// Kinetic plus elastic energy: (8/15) E* √R* δ^{5/2} per contact, the integral of k_n δ.
double total_energy(const Simulation& sim, double e_star) {
  double e = sim.kinetic_energy();
  const Particles& p = sim.particles();
  std::map<std::int64_t, double> radius;
  for (std::size_t i = 0; i < p.size(); ++i) radius[p.id[i]] = p.radius[i];
  for (const Contact& c : sim.contacts()) {
    const double ri = radius[c.id_i];
    const double reff = c.id_j < 0 ? ri : ri * radius[c.id_j] / (ri + radius[c.id_j]);
    e += 8.0 / 15.0 * e_star * std::sqrt(reff) * std::pow(c.overlap, 2.5);
  }
  return e;
}

// The Verlet energy error of one Hertz collision depends on where the contact starts between
// two steps: ±3e-4 of the pair's energy at 0.1 m/s and Δt = 1 µs, zero on average, so over
// 10⁴ collisions it random-walks to ~1e-4 of the total. The drift is measured at Δt = 1 µs
// (reported) and held to 1e-4 at Δt = 0.5 µs, where the per-collision error is 4× smaller.
struct Drift {
  long long collisions;
  double drift, worst;
};

// n³ spheres on a cubic lattice of the given spacing, centred in the box [0, n · spacing]³ of
// plane walls, random velocity components up to ±speed/2; e = 1 (β = 0: no damping), no
// friction (no sliding loss), no gravity, one thread.
Simulation elastic_lattice(int n, double spacing, double speed, unsigned seed, double dt, Precision precision) {
  SimulationConfig config;
  config.precision = precision;
  config.time_step = dt;
  config.gravity = Vec3::Zero();
  config.material.restitution = 1.0;
  config.material.friction = 0.0;
  config.threads = 1;
  std::mt19937_64 rng(seed);
  std::vector<ParticleInit> init;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        ParticleInit p{(i * n + j) * n + k, (Vec3(i, j, k) + Vec3::Constant(0.5)) * spacing, kRadius};
        p.v = speed * Vec3(uniform(rng), uniform(rng), uniform(rng));
        init.push_back(p);
      }
  return Simulation(init, config, box_of_walls(n * spacing));
}

// The total energy averaged over the next 1000 steps: during a contact the Verlet energy
// oscillates by O((Δt/t_c)²) of the pair's energy, which is not drift.
double window_mean(Simulation& sim) {
  const double e_star = effective_modulus(sim.config().material);
  double sum = 0;
  for (int k = 0; k < 1000; ++k) {
    sim.step(1);
    sum += total_energy(sim, e_star);
  }
  return sum / 1000;
}

Drift elastic_gas_drift(double dt, Precision precision = Precision::Double) {
  Simulation sim = elastic_lattice(7, 12 * 2 * kRadius / 7, 0.2, 11, dt, precision);
  const double e_star = effective_modulus(sim.config().material);
  const double e0 = total_energy(sim, e_star);
  std::set<std::pair<std::int64_t, std::int64_t>> touching, now;
  long long collisions = 0, steps = 0;
  double worst = 0;
  const double start = window_mean(sim);  // and at the end
  steps += 1000;
  while (collisions < 10000 && steps < 800000) {
    sim.step(1);
    ++steps;
    now.clear();
    for (const Contact& c : sim.contacts()) now.insert({c.id_i, c.id_j});
    for (const auto& pair : touching)
      if (!now.count(pair)) ++collisions;  // a contact that opened: one collision done
    touching.swap(now);
    if (steps % 100 == 0) worst = std::max(worst, std::abs(total_energy(sim, e_star) / e0 - 1));
  }
  const double end = window_mean(sim);
  steps += 1000;
  const double drift = end / start - 1;
  std::printf(
      "%s, dt = %.2g us: %lld collisions in %lld steps: energy drift %.2e (1000-step means), "
      "largest instantaneous excursion %.2e\n",
      precision_name(precision).c_str(), dt * 1e6, collisions, steps, drift, worst);
  return {collisions, drift, worst};
}

TEST(Conservation, ElasticFrictionlessGasDriftsLessThan1e4Over10000Collisions) {
  const Drift paper_step = elastic_gas_drift(1e-6);
  EXPECT_GE(paper_step.collisions, 10000);
  EXPECT_LT(std::abs(paper_step.drift), 3e-4);
  const Drift fine_step = elastic_gas_drift(0.5e-6);
  EXPECT_GE(fine_step.collisions, 10000);
  EXPECT_LT(std::abs(fine_step.drift), 1e-4);
  EXPECT_LT(fine_step.worst, 1e-4);
  const Drift mixed = elastic_gas_drift(0.5e-6, Precision::Mixed);
  EXPECT_GE(mixed.collisions, 10000);
  EXPECT_LT(std::abs(mixed.drift), 1e-4);
  EXPECT_LT(mixed.worst, 1e-4);
}

// 216 spheres on a cubic lattice 1 % closer than touching, in a box of plane walls as tight,
// with random velocities up to 1 cm/s; e = 1, no friction, no gravity: every one of the 756
// contacts (540 pairs, 216 on the walls) stays closed for 10⁵ steps while kinetic and elastic
// energy trade, so the Verlet error of contacts opening (the gas above) is absent. The total,
// averaged over 1000 steps at the start and the end, moves by less than 1e-5 in both
// precisions (measured: 4.8e-6 in each, the windows' own scatter).
double elastic_bed_drift(Precision precision) {
  Simulation sim = elastic_lattice(6, 0.99 * 2 * kRadius, 0.02, 13, 1e-6, precision);
  const double start = window_mean(sim);
  sim.step(98000);
  const double end = window_mean(sim);
  std::printf("%s: elastic bed, %zu contacts, energy drift over 1e5 steps %.2e (1000-step means)\n",
              precision_name(precision).c_str(), sim.contacts().size(), end / start - 1);
  EXPECT_EQ(sim.contacts().size(), 756u) << "a contact opened";
  return end / start - 1;
}

TEST(Conservation, AnElasticBedKeepsItsEnergyOver1e5StepsInBothPrecisions) {
  EXPECT_LT(std::abs(elastic_bed_drift(Precision::Double)), 1e-5);
  EXPECT_LT(std::abs(elastic_bed_drift(Precision::Mixed)), 1e-5);
}

}  // namespace
}  // namespace tpms::dem::test
