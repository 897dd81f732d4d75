#pragma once
// The poured packing fraction, the model powder's apparent density (PHYSICS.md §10): a dilute
// random cloud of the scene's powder (its sizes, at a packing fraction φ₀, default 0.3) fills a
// cylinder of diameter D_c to a height H₀ and is released at rest under gravity; it settles onto
// the closed flat floor of a container, a wall of revolution (revolved_wall.hpp), each sphere
// landing on those below it. The run ends when the bed is at rest (dem/settle.hpp: the energy
// rule on three checks in a row) or at the run time (at least twice the cloud's fall time). The
// bulk packing fraction is then measured over the centres 3 d_max clear of the side, 2 d_max
// above the floor and 3 d_max below the bed's surface (the height under which 98 % of the
// centres lie). ASTM B212 pours through the Hall funnel
// from 25 mm into a cup: a stream that lands faster than the cloud's spheres do (PHYSICS.md §10).
#include <cstdint>
#include <functional>

#include "config/scene_config.hpp"

namespace tpms::calibration {

struct PouredTestOptions {
  double container_dp = 20.0;   // D_c / d_p
  double cloud_fraction = 0.3;  // φ₀ of the released cloud
  double cloud_height = 3.0;    // H₀ / D_c
  double max_time = 1.0;        // s of simulated time before the test gives up on rest
  double check_every = 0.005;   // s between rest checks
};

struct PouredTestResult {
  std::size_t spheres = 0;
  double packing_fraction = 0.0;  // bulk, settled
  double bed_height_dp = 0.0;     // the surface's height over the floor, in d_p
  double time = 0.0;              // simulated (s)
  bool at_rest = false;
  double seconds = 0.0;  // wall time
};

// Throws Error naming an option out of range.
void check_poured_options(const PouredTestOptions& o);

// The poured test with c's material (cohesion set to kc, J/m³), bed sizes, max_overlap, time
// step and skin, and the cloud's seed `seed`. started(spheres, most steps) once the cloud is
// made; progress(share of the run time) after every check. Throws Error for options out of
// range (naming the value), a bed too low to measure, or an engine guard.
PouredTestResult run_poured_test(const config::SceneConfig& c, double kc, std::uint64_t seed,
                                 const PouredTestOptions& o, int threads,
                                 const std::function<void(std::size_t, std::int64_t)>& started = {},
                                 const std::function<void(double)>& progress = {});

}  // namespace tpms::calibration
