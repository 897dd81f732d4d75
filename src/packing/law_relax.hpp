#pragma once
// The bed's second relaxation, with the run's own contact law ([material], cohesion included;
// PHYSICS.md §5.1), as a LIGGGHTS input that seeds spheres and lets them relax would do:
// - `bed.relax = "contact_law"`: the FIRE bed run on periodic in the bed's box and without
//   gravity, either to rest (the evacuation's energy rule, dem/still_energy.hpp) and left at
//   rest, or, with `bed.relax_time`, run that long and left with the velocities it has then;
// - `bed.relax = "gravity"`: a bed settled under gravity before carving, as a powder bed lies in
//   the printer: the FIRE bed packed in the box extended along up (settling_box), run with the
//   contact law under gravity on a floor of its own frozen spheres, periodic across gravity, to
//   rest, then cut to the box.
#include <cstdint>
#include <functional>
#include <vector>

#include "common/vec3.hpp"
#include "config/scene_config.hpp"
#include "dem/simulation.hpp"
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

// bed.relax = "gravity": the time over which gravity is switched on, and the time after it for
// which the bed is still quenched (s).
inline constexpr double kGravityRamp = 0.004;
inline constexpr double kQuenchAfter = 0.002;

// The box a settled bed is packed in: `box` extended along the axis of `up` (which must be ±x,
// ±y or ±z) by 3 d_max below, so that the floor stays 2 d_max clear of the box, and above by
// 3 d_max plus room for the bed's compaction under its weight: the height times the larger of
// 5 % and 0.64/φ − 1 (no denser than random close packing).
surface::Box settling_box(const surface::Box& box, const Vec3& up, double largest_diameter, double packing_fraction);

// The bed packed in settling_box, run under gravity (−g up) with c's contact law, periodic
// along the two other axes, on a floor of its own spheres: those whose centres lie within d_max
// of the tall box's bottom face are frozen (powder resting on the powder below it, as in the
// printer's bed: no flat wall's layering, and no fall onto a floor). Gravity is switched on
// smoothly over kGravityRamp with the bed's kinetic energy quenched at its peaks (law_relax.cpp)
// until kQuenchAfter later; then it runs free until at rest by the rule of
// relax_with_contact_law, within kLawRelaxMaxTime of simulated time from its start. Returned at
// rest. progress and the Error as there.
dem::Simulation settle_under_gravity(const Bed& tall_bed, const surface::Box& tall, const config::SceneConfig& c,
                                     const std::function<void(double)>& progress = {});

// The settled bed cut to `box`: the spheres whose centres lie in it, in the tall bed's order,
// with their statistics (φ of their volume over the box's; contacts periodic across up) and
// the settling run's steps. Throws Error when the settled bed's surface (the height under which
// 98 % of its centres lie) is less than a largest diameter above the box's top face.
Bed settled_bed(const dem::Simulation& settled, const Bed& tall_bed, const surface::Box& box, const Vec3& up);

}  // namespace tpms::packing
