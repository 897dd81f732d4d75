#pragma once
// The sixteen compiled kernels of one cohesion slot: rolling none|CDT × walls absent|present ×
// periodic axes absent|present × precision double|mixed (force_kernel.hpp). Each slot's eight are instantiated in a
// translation unit of their own (kernels_no_cohesion.cpp, kernels_sjkr.cpp,
// kernels_sjkr_net_cap.cpp), so that a build compiles the three side by side;
// kernel_selection.cpp picks among them.
#include <memory>

#include "dem/force_kernel.hpp"

namespace tpms::dem {

template <class Cohesion>
std::unique_ptr<ForceKernel> make_kernel_of(bool rolling, bool walls, bool periodic, Precision precision) {
  const auto with_precision = [precision]<class Law, bool kWalls, bool kPeriodic>() -> std::unique_ptr<ForceKernel> {
    if (precision == Precision::Mixed) return std::make_unique<ContactForces<Law, kWalls, kPeriodic, FloatLanes>>();
    return std::make_unique<ContactForces<Law, kWalls, kPeriodic, Lanes>>();
  };
  const auto with_periodic = [&]<class Rolling, bool kWalls>() -> std::unique_ptr<ForceKernel> {
    using Law = ContactLaw<Cohesion, Rolling>;
    if (periodic) return with_precision.template operator()<Law, kWalls, true>();
    return with_precision.template operator()<Law, kWalls, false>();
  };
  const auto with_walls = [&]<class Rolling>() {
    if (walls) return with_periodic.template operator()<Rolling, true>();
    return with_periodic.template operator()<Rolling, false>();
  };
  if (rolling) return with_walls.template operator()<CdtRolling>();
  return with_walls.template operator()<NoRolling>();
}

extern template std::unique_ptr<ForceKernel> make_kernel_of<NoCohesion>(bool, bool, bool, Precision);
extern template std::unique_ptr<ForceKernel> make_kernel_of<SjkrCohesion>(bool, bool, bool, Precision);
extern template std::unique_ptr<ForceKernel> make_kernel_of<SjkrNetCapCohesion>(bool, bool, bool, Precision);

}  // namespace tpms::dem
