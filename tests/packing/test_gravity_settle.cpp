// The bed settled under gravity (bed.relax = "gravity", PHYSICS.md §5.1): at rest it is in
// static equilibrium (the floor carries the powder's weight, and a plane through the bed carries
// the weight above it, cohesion or not, and along −x as along z), the same bits on one and two
// threads, loaded more deeply at its bottom than at its top, and cut to a box it fills; a loose
// bed gets more room; a tilted up and a relax_time are refused.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "config/scene_config.hpp"
#include "dem/still_energy.hpp"
#include "packing/bed_contacts.hpp"
#include "packing/law_relax.hpp"
#include "packing/random_bed.hpp"
#include "packing/scene.hpp"

namespace tpms::packing {
namespace {

constexpr double kD = 45e-6;

config::SceneConfig settling(double kc_kj) {
  config::SceneConfig c;
  c.diameter = kD;
  c.material.cohesion_energy_density = 1e3 * kc_kj;
  c.relax = config::BedRelax::Gravity;
  return c;
}

surface::Box cube(double edge_in_d) {
  const double a = 0.5 * edge_in_d * kD;
  return {Vec3::Constant(-a), Vec3::Constant(a)};
}

struct Settling {
  surface::Box box, tall;
  Bed tall_bed;
};

Settling packed(double edge_in_d, const Vec3& up = Vec3::UnitZ()) {
  Settling s;
  s.box = cube(edge_in_d);
  s.tall = settling_box(s.box, up, kD, 0.62);
  BedOptions o;
  o.box = s.tall;
  s.tall_bed = pack_random_bed(o);
  return s;
}

// The force along up the contacts carry across the plane up·x = h0 onto what lies above it, and
// the weight of the mobile spheres whose centres lie above it (N).
struct Balance {
  double carried = 0.0, weight = 0.0;
};

Balance across(const dem::Simulation& sim, const Vec3& up, double h0) {
  const dem::Snapshot s = sim.snapshot();
  std::vector<double> h(s.id.size() + 1), mass(s.id.size() + 1);
  std::vector<bool> frozen(s.id.size() + 1);
  for (std::size_t k = 0; k < s.id.size(); ++k) {
    const auto i = static_cast<std::size_t>(s.id[k]);
    h[i] = up.dot(s.x[k]), frozen[i] = s.frozen[k];
    mass[i] = sim.config().material.density * 4.0 / 3.0 * std::numbers::pi * std::pow(s.radius[k], 3);
  }
  Balance b;
  for (std::size_t i = 1; i < h.size(); ++i)
    if (!frozen[i] && h[i] > h0) b.weight += mass[i] * dem::kGravity;
  for (const dem::Contact& c : sim.contacts()) {
    const auto i = static_cast<std::size_t>(c.id_i), j = static_cast<std::size_t>(c.id_j);
    if (h[i] > h0 && h[j] <= h0) b.carried += up.dot(c.force);  // the force on i, above
    if (h[j] > h0 && h[i] <= h0) b.carried -= up.dot(c.force);  // on j, above: the reaction
  }
  return b;
}

// The heights along up of the tall box's bottom face, and of its top.
std::pair<double, double> span(const surface::Box& tall, const Vec3& up) {
  const double a = up.dot(tall.lo), b = up.dot(tall.hi);
  return {std::min(a, b), std::max(a, b)};
}

TEST(GravitySettle, AtRestTheFloorAndEveryPlaneCarryTheWeightAboveThemWithAndWithoutCohesion) {
  const Settling s = packed(10);
  for (const double kc : {0.0, 35.0}) {
    const config::SceneConfig c = settling(kc);
    const dem::Simulation settled = settle_under_gravity(s.tall_bed, s.tall, c);
    const double n = static_cast<double>(settled.present_mobile_count());
    const double still = dem::still_energy_per_sphere(c.mean_sphere_mass(), kD, dem::kGravity);
    EXPECT_LT(settled.kinetic_energy(), n * still);
    const auto [bottom, top] = span(s.tall, Vec3::UnitZ());
    for (const double h0 : {bottom + kD, bottom + 0.3 * (top - bottom), bottom + 0.6 * (top - bottom)}) {
      const Balance b = across(settled, Vec3::UnitZ(), h0);
      std::printf("k_c = %g: across z = %.2f d_p above the tall box's floor, %.4g N carried of %.4g N above\n", kc,
                  (h0 - bottom) / kD, b.carried, b.weight);
      EXPECT_NEAR(b.carried, b.weight, 0.02 * b.weight) << "k_c = " << kc << ", h0 = " << h0;
    }
  }
}

TEST(GravitySettle, UpAlongMinusXSettlesTowardsPlusXAndIsCutToTheBox) {
  const Vec3 up = -Vec3::UnitX();
  const Settling s = packed(8, up);
  EXPECT_NEAR(s.tall.hi.x() - s.box.hi.x(), 3.0 * kD, 1e-12);  // 3 d_max below (along +x)
  EXPECT_NEAR(s.box.lo.x() - s.tall.lo.x(), 0.05 * 8 * kD + 3.0 * kD, 1e-12);
  EXPECT_EQ(s.tall.lo.z(), s.box.lo.z());
  config::SceneConfig c = settling(0);
  c.protocol.up = up;
  const dem::Simulation settled = settle_under_gravity(s.tall_bed, s.tall, c);
  const dem::Snapshot snap = settled.snapshot();
  for (std::size_t k = 0; k < snap.id.size(); ++k)  // the frozen floor: the layer at the tall box's +x face
    EXPECT_EQ(static_cast<bool>(snap.frozen[k]),
              s.tall_bed.centres[static_cast<std::size_t>(snap.id[k] - 1)].x() > s.tall.hi.x() - kD)
        << "sphere " << snap.id[k];
  const auto [bottom, top] = span(s.tall, up);
  const Balance b = across(settled, up, bottom + 0.4 * (top - bottom));
  EXPECT_NEAR(b.carried, b.weight, 0.02 * b.weight);
  const Bed bed = settled_bed(settled, s.tall_bed, s.box, up);
  for (const Vec3& x : bed.centres) EXPECT_TRUE(s.box.contains(x));
  EXPECT_GT(bed.stats.packing_fraction, 0.60);
  EXPECT_LT(bed.stats.packing_fraction, 0.645);
}

TEST(GravitySettle, ALooseBedGetsTheRoomItsCompactionNeeds) {
  const surface::Box box = cube(20);
  EXPECT_NEAR(settling_box(box, Vec3::UnitZ(), kD, 0.62).hi.z() - box.hi.z(), 0.05 * 20 * kD + 3 * kD, 1e-12);
  EXPECT_NEAR(settling_box(box, Vec3::UnitZ(), kD, 0.5).hi.z() - box.hi.z(), 0.28 * 20 * kD + 3 * kD, 1e-12);
}

TEST(GravitySettle, TheSameBitsOnOneAndTwoThreadsAndABedCutToTheBoxLoadedMostAtItsBottom) {
  const Settling s = packed(10);
  const config::SceneConfig c = settling(0);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const dem::Simulation one = settle_under_gravity(s.tall_bed, s.tall, c);
  omp_set_num_threads(2);
  const dem::Simulation two = settle_under_gravity(s.tall_bed, s.tall, c);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.step_count(), two.step_count());
  const dem::Snapshot a = one.snapshot(), b = two.snapshot();
  ASSERT_EQ(a.id, b.id);
  for (std::size_t k = 0; k < a.id.size(); ++k) ASSERT_EQ(a.x[k], b.x[k]) << "sphere " << a.id[k];

  const Bed bed = settled_bed(one, s.tall_bed, s.box, Vec3::UnitZ());
  ASSERT_EQ(bed.centres.size(), bed.stats.count);
  for (const Vec3& x : bed.centres) EXPECT_TRUE(s.box.contains(x));
  std::printf("cut: %zu spheres, phi %.4f (FIRE's %.4f), %.3f contacts a sphere, mean overlap %.5f d_p, deepest %.5f\n",
              bed.centres.size(), bed.stats.packing_fraction, s.tall_bed.stats.packing_fraction,
              bed.stats.contacts_per_sphere, bed.stats.mean_overlap, bed.stats.deepest_overlap);
  EXPECT_GT(bed.stats.packing_fraction, 0.60);
  EXPECT_LT(bed.stats.packing_fraction, 0.645);
  EXPECT_EQ(bed.stats.relax_steps, one.step_count());
  EXPECT_GT(bed.stats.contacts_per_sphere, 3.0);
  // Hertz under a load growing with depth: the lower half's contacts are deeper.
  std::vector<Vec3> lower, upper;
  std::vector<double> r_lower, r_upper;
  for (std::size_t i = 0; i < bed.centres.size(); ++i) {
    (bed.centres[i].z() < 0.0 ? lower : upper).push_back(bed.centres[i]);
    (bed.centres[i].z() < 0.0 ? r_lower : r_upper).push_back(0.5 * bed.diameters[i]);
  }
  const BedContacts lo = bed_contacts(lower, r_lower, s.box, {true, true, false}, kD);
  const BedContacts hi = bed_contacts(upper, r_upper, s.box, {true, true, false}, kD);
  std::printf("mean overlap: lower half %.5f d_p, upper half %.5f d_p\n", lo.mean_overlap, hi.mean_overlap);
  EXPECT_GT(lo.mean_overlap, 1.2 * hi.mean_overlap);

  surface::Box above = s.box;  // a box reaching past the settled bed's surface
  above.hi.z() = s.tall.hi.z();
  EXPECT_THROW(settled_bed(one, s.tall_bed, above, Vec3::UnitZ()), Error);
}

TEST(GravitySettle, ASceneOfASettledBedAndWhatIsRefused) {
  config::SceneConfig c = settling(0);
  c.shell.cell_size = 12 * kD;
  c.shell.thickness = 2 * kD;
  const Scene s = make_scene(c, "test");
  EXPECT_GT(s.bed.packing_fraction, 0.60);
  EXPECT_LT(s.bed.packing_fraction, 0.645);
  EXPECT_GT(s.counts.trapped, 0u);

  config::SceneConfig tilted = c;
  tilted.protocol.up = Vec3(1.0, 0.0, 1.0).normalized();
  try {
    config::validate(tilted);
    ADD_FAILURE() << "a tilted up was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("allowed: up along"), std::string::npos) << e.what();
  }
  config::SceneConfig timed = c;
  timed.relax_time = 1e-3;
  EXPECT_THROW(config::validate(timed), Error);
}

}  // namespace
}  // namespace tpms::packing
