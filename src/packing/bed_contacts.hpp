#pragma once
// The contacts of a bed of spheres, by a cell list: what `pack` and `import` report for a bed
// (PHYSICS.md §5.1), and what the packing protocols are compared by (docs/PAPER_SCALE.md).
#include <array>
#include <vector>

#include "common/vec3.hpp"
#include "surface/box.hpp"

namespace tpms::packing {

struct BedContacts {
  double deepest_overlap = 0.0;      // the deepest overlap, a fraction of the pair's smaller diameter
  double mean_coordination = 0.0;    // neighbours closer than 1.01 (R_i + R_j), per sphere
  double contacts_per_sphere = 0.0;  // touching neighbours (δ > 0), per sphere
  double mean_overlap = 0.0;         // mean δ/d_p over the touching pairs (0 when none touch)
};

// x inside box (along a periodic axis a pair meets through its nearest image); d_p the unit
// of mean_overlap.
BedContacts bed_contacts(const std::vector<Vec3>& x, const std::vector<double>& radius, const surface::Box& box,
                         const std::array<bool, 3>& periodic, double diameter);

}  // namespace tpms::packing
