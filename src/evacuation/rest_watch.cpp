#include "evacuation/rest_watch.hpp"

#include <algorithm>

namespace tpms::evacuation {

bool RestWatch::observe(const RetentionRow& row) {
  peak_energy_ = std::max(peak_energy_, row.kinetic_energy);
  const bool lost = started_ && row.count != count_;
  if (!started_ || lost || !(row.kinetic_energy < kRestEnergyFraction * peak_energy_))
    moving_until_ = row.t_norm;
  started_ = true;
  count_ = row.count;
  return row.t_norm - moving_until_ >= kRestStretch;
}

std::size_t first_rest_row(const std::vector<RetentionRow>& rows) {
  RestWatch watch;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (watch.observe(rows[k])) return k;
  return rows.size();
}

}  // namespace tpms::evacuation
