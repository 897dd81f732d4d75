#pragma once
// The random bed of PHYSICS.md §5.1: spheres of one diameter, or drawn from a size
// distribution, seeded at random in a box and relaxed to the target packing fraction, periodic
// while packing (so the box faces carry no wall effect), until no overlap is deeper than a set
// fraction of the smaller sphere's diameter. Reproducible from its seed, whatever the thread
// count.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "common/vec3.hpp"
#include "config/size_distribution.hpp"
#include "packing/bed_contacts.hpp"
#include "surface/box.hpp"

namespace tpms::packing {

struct BedOptions {
  surface::Box box;
  double diameter = 45e-6;                        // d_p (m): every sphere's, or the distribution's reference
  std::optional<config::SizeDistribution> sizes;  // none: one diameter
  double packing_fraction = 0.62;                 // φ
  double max_overlap = 0.005;  // deepest overlap allowed at the end, fraction of the smaller diameter
  std::uint64_t seed = 1;
  int max_iterations = 200000;
};

struct BedStats {
  std::size_t count = 0;
  double packing_fraction = 0.0;
  double deepest_overlap = 0.0;      // fraction of the smaller diameter of the pair
  double mean_coordination = 0.0;    // neighbours closer than 1.01 (R_i + R_j), per sphere
  double contacts_per_sphere = 0.0;  // touching neighbours, per sphere
  double mean_overlap = 0.0;         // mean δ/d_p of the touching pairs
  int iterations = 0;                // FIRE steps
  std::int64_t relax_steps = 0;      // steps of the contact-law relaxation (bed.relax = "contact_law")
  double seconds = 0.0;

  void set(const BedContacts& c) {
    deepest_overlap = c.deepest_overlap, mean_coordination = c.mean_coordination;
    contacts_per_sphere = c.contacts_per_sphere, mean_overlap = c.mean_overlap;
  }
};

struct Bed {
  std::vector<Vec3> centres;      // inside [box.lo, box.hi)
  std::vector<double> diameters;  // of each sphere (m)
  double diameter = 0.0;          // d_p
  double largest_diameter = 0.0;
  BedStats stats;
};

// progress(iteration, deepest overlap as a fraction of d_p), called every few hundred steps.
// Throws Error if the options are invalid or the relaxation does not converge.
Bed pack_random_bed(const BedOptions& options, const std::function<void(int, double)>& progress = {});

}  // namespace tpms::packing
