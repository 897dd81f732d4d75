// `[bed] packing_fraction = "poured"` (PHYSICS.md §10): the packing fraction of the bed measured
// as the poured test measures it, on the config's own powder, before the bed is packed.
#include <cmath>
#include <cstdio>

#include "calibration/poured_test.hpp"
#include "commands.hpp"
#include "common/error.hpp"
#include "common/number_text.hpp"
#include "common/units.hpp"
#include "evacuation/progress_bar.hpp"

namespace tpms::cli {

config::SceneConfig with_poured_packing(config::SceneConfig c, double kc, std::uint64_t seed, int threads) {
  if (!c.poured_packing) return c;
  const calibration::PouredTestOptions o;
  evacuation::ProgressBar bar("pour k_c " + exact(kilojoules_per_m3(kc)) + " seed " + std::to_string(seed));
  const calibration::PouredTestResult r =
      calibration::run_poured_test(c, kc, seed, o, threads, {}, [&](double f) { bar.update(f, ""); });
  bar.finish();
  if (!r.at_rest)
    throw Error("bed.packing_fraction = \"poured\": the poured bed (k_c " + exact(kilojoules_per_m3(kc)) +
                " kJ/m^3, seed " + std::to_string(seed) + ") was not at rest after " + exact(o.max_time) +
                " s, at phi = " + exact(std::round(r.packing_fraction * 1e4) / 1e4) +
                "; give a number instead (calibrate --test apparent-density --max-time longer measures it)");
  std::printf(
      "bed.packing_fraction = \"poured\": phi = %.4f, the poured test's (PHYSICS.md §10: %zu spheres in a "
      "container %g d_p wide) at k_c %g kJ/m^3, seed %llu, %.1f s\n",
      r.packing_fraction, r.spheres, o.container_dp, kilojoules_per_m3(kc), static_cast<unsigned long long>(seed),
      r.seconds);
  std::fflush(stdout);
  c.packing_fraction = r.packing_fraction;
  c.poured_packing = false;
  return c;
}

}  // namespace tpms::cli
