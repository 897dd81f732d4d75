#pragma once
// The random bed of PHYSICS.md §5.1: monodisperse spheres seeded at random in a box and relaxed to
// the target packing fraction, periodic while packing (so the box faces carry no wall
// effect), until no overlap is deeper than a set fraction of d_p. Reproducible from its seed,
// whatever the thread count.
#include <cstdint>
#include <functional>
#include <vector>

#include "common/vec3.hpp"
#include "surface/box.hpp"

namespace tpms::packing {

struct BedOptions {
  surface::Box box;
  double diameter = 45e-6;          // d_p (m)
  double packing_fraction = 0.62;   // φ
  double max_overlap = 0.005;       // deepest overlap allowed at the end, fraction of d_p
  std::uint64_t seed = 1;
  int max_iterations = 200000;
};

struct BedStats {
  std::size_t count = 0;
  double packing_fraction = 0.0;
  double deepest_overlap = 0.0;     // fraction of d_p
  double mean_coordination = 0.0;   // neighbours closer than 1.01 d_p, per sphere
  int iterations = 0;               // FIRE steps
  double seconds = 0.0;
};

struct Bed {
  std::vector<Vec3> centres;        // inside [box.lo, box.hi)
  double diameter = 0.0;
  BedStats stats;
};

// progress(iteration, deepest overlap as a fraction of d_p), called every few hundred steps.
// Throws Error if the options are invalid or the relaxation does not converge.
Bed pack_random_bed(const BedOptions& options,
                    const std::function<void(int, double)>& progress = {});

}  // namespace tpms::packing
