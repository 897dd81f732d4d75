// The short fixed list of compiled kernels a scene chooses from, once, at start (issue 3
// point 3): no per-pair runtime branch for an effect the scene does not have.
#include "dem/force_kernel.hpp"

namespace tpms::dem {

namespace {
template <class Cohesion, class Rolling>
std::unique_ptr<ForceKernel> with_walls(bool walls) {
  using Law = ContactLaw<Cohesion, Rolling>;
  if (walls) return std::make_unique<ContactForces<Law, true>>();
  return std::make_unique<ContactForces<Law, false>>();
}
}  // namespace

std::unique_ptr<ForceKernel> make_force_kernel(bool cohesion, bool rolling, bool walls) {
  if (cohesion && rolling) return with_walls<SjkrCohesion, CdtRolling>(walls);
  if (cohesion) return with_walls<SjkrCohesion, NoRolling>(walls);
  if (rolling) return with_walls<NoCohesion, CdtRolling>(walls);
  return with_walls<NoCohesion, NoRolling>(walls);
}

}  // namespace tpms::dem
