#include "evacuation/rest_watch.hpp"

#include <algorithm>

#include "dem/material.hpp"

namespace tpms::evacuation {

double still_energy_per_sphere(double density, double diameter, double gravity) {
  return 0.5 * dem::sphere_mass(density, diameter) * kRestSpeedFraction * kRestSpeedFraction * gravity * diameter;
}

bool RestWatch::observe(const RetentionRow& row) {
  peak_energy_ = std::max(peak_energy_, row.kinetic_energy);
  const bool lost = started_ && row.count != count_;
  const bool still = row.kinetic_energy < kRestEnergyFraction * peak_energy_ ||
                     row.kinetic_energy < still_energy_ * static_cast<double>(row.count);
  if (!started_ || lost || !still) moving_until_ = row.t_norm;
  started_ = true;
  count_ = row.count;
  return row.t_norm - moving_until_ >= kRestStretch;
}

std::size_t first_rest_row(const std::vector<RetentionRow>& rows, double still_energy) {
  RestWatch watch(still_energy);
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (watch.observe(rows[k])) return k;
  return rows.size();
}

}  // namespace tpms::evacuation
