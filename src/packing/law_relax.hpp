#pragma once
// The bed's second relaxation, `bed.relax = "contact_law"` (PHYSICS.md §5.1): the FIRE bed run
// on with the run's own contact law ([material], cohesion included), periodic in the bed's box
// and without gravity, as a LIGGGHTS input that seeds spheres and lets them relax would do.
// Either run to rest (the evacuation's energy rule, dem/still_energy.hpp) and left at rest, or,
// with `bed.relax_time`, run that long and left with the velocities it has then.
#include <cstdint>
#include <functional>
#include <vector>

#include "common/vec3.hpp"
#include "config/scene_config.hpp"
#include "packing/random_bed.hpp"

namespace tpms::packing {

struct LawRelaxed {
  std::vector<Vec3> centres, v, omega;  // in the bed's order; v and omega zero when run to rest
  std::int64_t steps = 0;
};

// The longest relaxation to rest (s of simulated time) before it is refused.
inline constexpr double kLawRelaxMaxTime = 0.05;

// progress(fraction of the longest relaxation done). Throws Error when the bed does not come to
// rest within kLawRelaxMaxTime, naming its kinetic energy and the bound.
LawRelaxed relax_with_contact_law(const Bed& bed, const surface::Box& box, const config::SceneConfig& c,
                                  const std::function<void(double)>& progress = {});

}  // namespace tpms::packing
