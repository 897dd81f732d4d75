// The short fixed list of compiled kernels a scene chooses from, once, at start: no per-pair
// runtime branch for an effect the scene does not have.
#include "dem/force_kernel.hpp"

namespace tpms::dem {

namespace {
template <class Cohesion, class Rolling, bool kWalls>
std::unique_ptr<ForceKernel> with_periodic(bool periodic) {
  using Law = ContactLaw<Cohesion, Rolling>;
  if (periodic) return std::make_unique<ContactForces<Law, kWalls, true>>();
  return std::make_unique<ContactForces<Law, kWalls, false>>();
}

template <class Cohesion, class Rolling>
std::unique_ptr<ForceKernel> with_walls(bool walls, bool periodic) {
  if (walls) return with_periodic<Cohesion, Rolling, true>(periodic);
  return with_periodic<Cohesion, Rolling, false>(periodic);
}

template <class Cohesion>
std::unique_ptr<ForceKernel> with_rolling(bool rolling, bool walls, bool periodic) {
  if (rolling) return with_walls<Cohesion, CdtRolling>(walls, periodic);
  return with_walls<Cohesion, NoRolling>(walls, periodic);
}
}  // namespace

// Without cohesion the cap sees the same force either way: one kernel for both.
std::unique_ptr<ForceKernel> make_force_kernel(bool cohesion, CoulombCap cap, bool rolling, bool walls, bool periodic) {
  if (!cohesion) return with_rolling<NoCohesion>(rolling, walls, periodic);
  if (cap == CoulombCap::Net) return with_rolling<SjkrNetCapCohesion>(rolling, walls, periodic);
  return with_rolling<SjkrCohesion>(rolling, walls, periodic);
}

}  // namespace tpms::dem
