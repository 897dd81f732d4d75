#pragma once
// Ends a run that has come to rest: a cell that jammed (cohesive powder arched over the
// necks) or drained as far as it will goes on at full cost for nothing. At every output the
// watch looks at the retention row: the run is at rest once, for kRestStretch of t/√(2L/g),
// no trapped sphere has left and the kinetic energy of those still there has stayed below
// dem::kRestEnergyFraction of its peak so far or below that of spheres moving at
// dem::kStillSpeedFraction of √(g d_p) (a bed that jams at once never has much of a peak to compare with). The decision
// depends on the rows and the run's config alone, so a resumed run, which reads its rows back,
// decides exactly as an uninterrupted one. While the part vibrates ([protocol], PHYSICS.md §7)
// the powder counts as moving, so the stretch begins at the vibration's end at the earliest.
#include <cstddef>
#include <vector>

#include "config/scene_config.hpp"
#include "dem/still_energy.hpp"
#include "evacuation/retention.hpp"

namespace tpms::evacuation {

inline constexpr double kRestStretch = 0.5;  // of t/√(2L/g): three outputs at the study's spacing

class RestWatch {
 public:
  // still_energy: the kinetic energy per sphere below which the bed counts as still whatever
  // its peak (dem::still_energy_per_sphere; 0 compares with the peak only); shaken_until: the
  // t/√(2L/g) up to which the part moves (the end of its vibration or tilts; infinity while it
  // spins; 0: it never moves).
  explicit RestWatch(double still_energy, double shaken_until = 0.0)
      : still_energy_(still_energy), moving_until_(shaken_until) {}

  // Takes the next output row; true when the run is at rest at this row.
  bool observe(const RetentionRow& row);

 private:
  double still_energy_;
  bool started_ = false;
  std::int64_t count_ = 0;
  double peak_energy_ = 0.0;
  // t/√(2L/g) of the last row with a loss or energy above the fraction, or of the part's
  // vibration's end if later
  double moving_until_;
};

// The watch of a run of config c: c's mean sphere mass and d_p, and c's vibration.
RestWatch rest_watch_for(const config::SceneConfig& c);

// The first of a run's rows at which the watch finds it at rest; rows.size() if none.
std::size_t first_rest_row(const std::vector<RetentionRow>& rows, RestWatch watch);

}  // namespace tpms::evacuation
