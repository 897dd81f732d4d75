#pragma once
// The fixed-base heap test (PHYSICS.md §8): a column of the scene's powder, a random bed of
// its sizes at its packing fraction, of radius R_b and height H, stands on a rough base disk
// of the same radius (the bed's spheres below z = 0, frozen) and is released at rest under
// gravity: the cylinder around it lifted at once. Powder that runs over the rim falls and is
// removed; what stays is a cone whose angle is the angle of repose on a fixed base (ISO 4324's
// heap on a base of fixed diameter, here formed by a released column instead of a funnel's
// stream). The run ends when the heap is at rest: no sphere removed over the last two checks
// and the kinetic energy below 10⁻⁴ of its peak or below that of every sphere moving at
// 0.01 √(g d_p) (the evacuation's rest rule, rest_watch.hpp), after at least the column's fall
// time √(2H/g). A column that keeps more than half its spheres on the base has not slumped
// into a cone (a cone of angle θ on the base holds tan θ / (3 H/R_b) of the column: half of it at
// 66° for H = 1.5 R_b): cohesion holds a steep or vertical face, and the test reports 90°.
#include <cstdint>
#include <functional>

#include "calibration/heap_angle.hpp"
#include "config/scene_config.hpp"

namespace tpms::calibration {

struct HeapTestOptions {
  double base_radius_dp = 12.0;    // R_b in d_p
  double column_height = 1.5;      // H / R_b
  double base_thickness_dp = 2.0;  // the frozen base layer (at least the largest diameter)
  double max_time = 0.5;           // s of simulated time before the test gives up on rest
  double check_every = 0.005;      // s between rest checks
};

inline constexpr double kStandingFraction = 0.5;

struct HeapTestResult {
  HeapAngle angle;                   // degrees = 90 where the column stands
  bool stands = false;               // more than kStandingFraction of the column stayed on the base
  std::size_t column = 0, base = 0;  // released spheres, frozen base spheres
  double time = 0.0;                 // simulated (s)
  bool at_rest = false;
  double seconds = 0.0;  // wall time
};

// The heap test with c's material (cohesion set to kc, J/m³), bed sizes, packing fraction,
// time step and skin, and the bed's seed `seed`. progress(t, max_time) after every check.
// Throws Error for options out of range (naming the value) or an engine guard.
HeapTestResult run_heap_test(const config::SceneConfig& c, double kc, std::uint64_t seed, const HeapTestOptions& o,
                             int threads, const std::function<void(double, double)>& progress = {});

}  // namespace tpms::calibration
