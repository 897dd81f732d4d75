// The short fixed list of compiled kernels a scene chooses from, once, at start: no per-pair
// runtime branch for an effect the scene does not have.
#include "dem/force_kernel.hpp"

namespace tpms::dem {

namespace {
template <class Cohesion, class Rolling>
std::unique_ptr<ForceKernel> with_walls(bool walls) {
  using Law = ContactLaw<Cohesion, Rolling>;
  if (walls) return std::make_unique<ContactForces<Law, true>>();
  return std::make_unique<ContactForces<Law, false>>();
}

template <class Cohesion>
std::unique_ptr<ForceKernel> with_rolling(bool rolling, bool walls) {
  if (rolling) return with_walls<Cohesion, CdtRolling>(walls);
  return with_walls<Cohesion, NoRolling>(walls);
}
}  // namespace

// Without cohesion the cap sees the same force either way: one kernel for both.
std::unique_ptr<ForceKernel> make_force_kernel(bool cohesion, CoulombCap cap, bool rolling, bool walls) {
  if (!cohesion) return with_rolling<NoCohesion>(rolling, walls);
  if (cap == CoulombCap::Net) return with_rolling<SjkrNetCapCohesion>(rolling, walls);
  return with_rolling<SjkrCohesion>(rolling, walls);
}

}  // namespace tpms::dem
