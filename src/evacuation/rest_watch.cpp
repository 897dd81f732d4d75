#include "evacuation/rest_watch.hpp"

#include <algorithm>

#include "dem/material.hpp"
#include "dem/simulation_config.hpp"
#include "evacuation/scales.hpp"

namespace tpms::evacuation {

bool RestWatch::observe(const RetentionRow& row) {
  peak_energy_ = std::max(peak_energy_, row.kinetic_energy);
  const bool lost = started_ && row.count != count_;
  const bool still = row.kinetic_energy < dem::kRestEnergyFraction * peak_energy_ ||
                     row.kinetic_energy < still_energy_ * static_cast<double>(row.count);
  if (!started_ || lost || !still) moving_until_ = std::max(moving_until_, row.t_norm);
  started_ = true;
  count_ = row.count;
  return row.t_norm - moving_until_ >= kRestStretch;
}

RestWatch rest_watch_for(const config::SceneConfig& c) {
  const Scales scales{c.shell.cell_size, dem::kGravity};
  const dem::Vibration v = config::resolved_vibration(c);
  const double shaken_until = std::max(v.active() ? v.end() : 0.0, config::resolved_rotation(c).moves_until());
  return RestWatch(dem::still_energy_per_sphere(c.mean_sphere_mass(), c.diameter, scales.gravity),
                   shaken_until / scales.time());
}

std::size_t first_rest_row(const std::vector<RetentionRow>& rows, RestWatch watch) {
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (watch.observe(rows[k])) return k;
  return rows.size();
}

}  // namespace tpms::evacuation
