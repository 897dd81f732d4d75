#pragma once
// A measured angle of repose read as k_c (PHYSICS.md §8): the heap test's angle at each k_c is
// the mean over repeated packings (seeds), with their sample standard deviation; the k_c that
// matches a measured angle is where the piecewise-linear curve of the means through the k_c
// values first reaches it, and its uncertainty the k_c range between where the curves of
// mean + sd and mean − sd reach it.
#include <optional>
#include <vector>

namespace tpms::calibration {

struct AngleAtKc {
  double kc = 0.0;              // J/m³
  std::vector<double> degrees;  // one per seed
  double mean() const;
  double sd() const;  // sample standard deviation; 0 for one seed
};

struct KcMatch {
  double kc = 0.0;                        // J/m³, on the curve of the means
  std::optional<double> kc_low, kc_high;  // where mean + sd and mean − sd reach the angle; none where
                                          // that curve does not reach it within the k_c range
};

// Throws Error naming the angle and the range covered when the means never reach it.
KcMatch match_kc(const std::vector<AngleAtKc>& curve, double measured_degrees);

}  // namespace tpms::calibration
