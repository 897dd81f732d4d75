// The bed's contacts (packing/bed_contacts.hpp) against a brute-force count, and the
// contact-law relaxation (bed.relax = "contact_law", PHYSICS.md §5.1): a cohesive bed comes to
// rest with its contacts at the law's equilibrium overlap, φ unchanged, the same bits on one and
// two threads; with bed.relax_time it stops then and the scene keeps its velocities.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "config/scene_config.hpp"
#include "packing/bed_contacts.hpp"
#include "packing/law_relax.hpp"
#include "packing/random_bed.hpp"
#include "packing/scene.hpp"

namespace tpms::packing {
namespace {

constexpr double kD = 45e-6;

BedOptions cube(double edge_in_d) {
  BedOptions o;
  const double a = 0.5 * edge_in_d * kD;
  o.box = {Vec3::Constant(-a), Vec3::Constant(a)};
  return o;
}

std::vector<double> radii(const Bed& bed) {
  std::vector<double> r;
  for (const double d : bed.diameters) r.push_back(0.5 * d);
  return r;
}

// Every pair, with the periodic minimum image along the periodic axes.
BedContacts brute_force(const std::vector<Vec3>& x, double radius, const surface::Box& box, bool periodic) {
  const Vec3 size = box.size();
  BedContacts c;
  std::size_t near = 0, touching = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      Vec3 d = x[i] - x[j];
      if (periodic)
        for (int k = 0; k < 3; ++k) d[k] -= size[k] * std::round(d[k] / size[k]);
      const double delta = 2.0 * radius - d.norm();
      near += d.norm() < 1.01 * 2.0 * radius;
      if (delta > 0.0) ++touching, sum += delta / kD, c.deepest_overlap = std::max(c.deepest_overlap, delta / kD);
    }
  c.mean_coordination = 2.0 * static_cast<double>(near) / static_cast<double>(x.size());
  c.contacts_per_sphere = 2.0 * static_cast<double>(touching) / static_cast<double>(x.size());
  c.mean_overlap = touching ? sum / static_cast<double>(touching) : 0.0;
  return c;
}

void expect_same(const BedContacts& a, const BedContacts& b) {
  EXPECT_NEAR(a.deepest_overlap, b.deepest_overlap, 1e-12);
  EXPECT_DOUBLE_EQ(a.mean_coordination, b.mean_coordination);
  EXPECT_DOUBLE_EQ(a.contacts_per_sphere, b.contacts_per_sphere);
  EXPECT_NEAR(a.mean_overlap, b.mean_overlap, 1e-12);
}

TEST(BedContacts, CountAsEveryPairDoesAcrossPeriodicFacesAndWithout) {
  const BedOptions o = cube(7);
  const Bed bed = pack_random_bed(o);
  const BedContacts periodic = bed_contacts(bed.centres, radii(bed), o.box, {true, true, true}, kD);
  std::printf("%zu spheres: %.3f touching a sphere, coordination %.3f, mean overlap %.5f d_p, deepest %.5f\n",
              bed.centres.size(), periodic.contacts_per_sphere, periodic.mean_coordination, periodic.mean_overlap,
              periodic.deepest_overlap);
  expect_same(periodic, brute_force(bed.centres, 0.5 * kD, o.box, true));
  expect_same(bed_contacts(bed.centres, radii(bed), o.box, {false, false, false}, kD),
              brute_force(bed.centres, 0.5 * kD, o.box, false));
  EXPECT_GT(periodic.contacts_per_sphere, 1.0);  // FIRE stops with many shallow overlaps left
  EXPECT_DOUBLE_EQ(bed.stats.contacts_per_sphere, periodic.contacts_per_sphere);
}

// δ at which Hertz's (4/3) E* √R* δ^{3/2} equals SJKR's k_c π (2 R* δ − δ²/4), two equal spheres.
double equilibrium_overlap(const dem::Material& m, double radius) {
  const double e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
  const double r_star = 0.5 * radius;
  const auto net = [&](double d) {
    return 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(d, 1.5) -
           m.cohesion_energy_density * std::numbers::pi * (2.0 * r_star * d - 0.25 * d * d);
  };
  double lo = 1e-12 * radius, hi = radius;
  for (int k = 0; k < 200; ++k) (net(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
  return lo;
}

config::SceneConfig cohesive(double kc_kj) {
  config::SceneConfig c;
  c.diameter = kD;
  c.material.cohesion_energy_density = 1e3 * kc_kj;
  c.relax = config::BedRelax::ContactLaw;
  return c;
}

TEST(LawRelax, ACohesiveBedComesToRestAtTheLawsEquilibriumOverlapOnAnyThreadCount) {
  const BedOptions o = cube(7);
  const Bed bed = pack_random_bed(o);
  const config::SceneConfig c = cohesive(35);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const LawRelaxed one = relax_with_contact_law(bed, o.box, c);
  omp_set_num_threads(2);
  const LawRelaxed two = relax_with_contact_law(bed, o.box, c);
  omp_set_num_threads(threads);
  ASSERT_EQ(one.centres.size(), bed.centres.size());
  for (std::size_t i = 0; i < one.centres.size(); ++i) {
    ASSERT_EQ(one.centres[i], two.centres[i]) << "sphere " << i;
    EXPECT_TRUE(o.box.contains(one.centres[i]));
    EXPECT_EQ(one.v[i], Vec3::Zero());  // left at rest
  }
  EXPECT_EQ(one.steps, two.steps);
  const BedContacts after = bed_contacts(one.centres, radii(bed), o.box, {true, true, true}, kD);
  const double eq = equilibrium_overlap(c.material, 0.5 * kD) / kD;
  std::printf(
      "at rest after %lld steps: %.3f contacts a sphere (FIRE's bed %.3f), mean overlap %.5f d_p "
      "against the pair's equilibrium %.5f, deepest %.5f\n",
      static_cast<long long>(one.steps), after.contacts_per_sphere, bed.stats.contacts_per_sphere, after.mean_overlap,
      eq, after.deepest_overlap);
  EXPECT_GE(one.steps, 1000);  // not before the rule's earliest 1 ms
  EXPECT_LT(one.steps, static_cast<std::int64_t>(kLawRelaxMaxTime / c.run.time_step));
  EXPECT_NEAR(after.mean_overlap, eq, 0.15 * eq);  // the contacts sit at the cohesive equilibrium
  EXPECT_LT(after.deepest_overlap, 3.0 * eq);
  EXPECT_GT(after.contacts_per_sphere, 2.0);
}

TEST(LawRelax, ARelaxTimeStopsItThenAndTheSceneKeepsItsVelocities) {
  config::SceneConfig c = cohesive(35);
  c.shell.cell_size = 12 * kD;
  c.shell.thickness = 2 * kD;
  c.relax_time = 2e-4;
  const Scene s = make_scene(c, "test");
  EXPECT_EQ(s.bed.relax_steps, 200);
  ASSERT_EQ(s.v.size(), s.x.size());
  ASSERT_EQ(s.omega.size(), s.x.size());
  double fastest = 0.0;
  for (std::size_t i = 0; i < s.v.size(); ++i)
    if (s.role[i] == Role::Trapped) fastest = std::max(fastest, s.v[i].norm());
  std::printf("after 0.2 ms: the fastest trapped sphere at %.3g m/s\n", fastest);
  EXPECT_GT(fastest, 1e-4);
  c.relax_time = 0.0;  // to rest: no velocities in the scene
  const Scene rest = make_scene(c, "test");
  EXPECT_TRUE(rest.v.empty());
  EXPECT_GE(rest.bed.relax_steps, 1000);
  EXPECT_NEAR(rest.bed.packing_fraction, s.bed.packing_fraction, 0.0);
}

}  // namespace
}  // namespace tpms::packing
