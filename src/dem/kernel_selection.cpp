// The short fixed list of compiled kernels a scene chooses from, once, at start: no per-pair
// runtime branch for an effect the scene does not have.
#include "dem/kernel_family.hpp"

namespace tpms::dem {

// Without cohesion the cap sees the same force either way: one kernel for both.
std::unique_ptr<ForceKernel> make_force_kernel(bool cohesion, CoulombCap cap, bool rolling, bool walls, bool periodic,
                                               Precision precision) {
  if (!cohesion) return make_kernel_of<NoCohesion>(rolling, walls, periodic, precision);
  if (cap == CoulombCap::Net) return make_kernel_of<SjkrNetCapCohesion>(rolling, walls, periodic, precision);
  return make_kernel_of<SjkrCohesion>(rolling, walls, periodic, precision);
}

}  // namespace tpms::dem
