#pragma once
// retention_band.csv of N realizations (PHYSICS.md §11): at every output step, the order
// statistics of the realizations' retention: median, quartiles, lowest and highest. A
// realization that ended at rest before a step holds its last retention there, as its
// summary.json says it would (run.stop_at_rest). t_norm is the first realization's, whose time
// step is the config's (the others' differ by parts in 10^7).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "evacuation/retention.hpp"

namespace tpms::evacuation {

struct BandRow {
  std::int64_t step;
  double t_norm;
  double median, q1, q3, min, max;  // percent
};

// The p-quantile (0 <= p <= 1) of sorted values, linear between order statistics (Hyndman and
// Fan's type 7, numpy's default): x[h] with h = (n − 1) p, interpolated. Throws Error if empty.
double quantile(const std::vector<double>& sorted, double p);

// The band of curves (each a realization's retention.csv rows, all on one output schedule).
// Throws Error if there are none, or their steps differ where they overlap.
std::vector<BandRow> retention_band(const std::vector<std::vector<RetentionRow>>& curves);

void write_retention_band(const std::filesystem::path& path, const std::vector<BandRow>& rows);

}  // namespace tpms::evacuation
