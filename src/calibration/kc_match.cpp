#include "calibration/kc_match.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/error.hpp"
#include "common/number_text.hpp"

namespace tpms::calibration {

double AngleAtKc::mean() const {
  return degrees.empty() ? 0.0
                         : std::accumulate(degrees.begin(), degrees.end(), 0.0) / static_cast<double>(degrees.size());
}

double AngleAtKc::sd() const {
  if (degrees.size() < 2) return 0.0;
  const double m = mean();
  double s = 0.0;
  for (double a : degrees) s += (a - m) * (a - m);
  return std::sqrt(s / static_cast<double>(degrees.size() - 1));
}

namespace {
// The first k_c where the piecewise-linear curve through (kc[k], y[k]) reaches `target`.
std::optional<double> first_reach(const std::vector<AngleAtKc>& c, const std::vector<double>& y, double target) {
  for (std::size_t k = 0; k + 1 < c.size(); ++k) {
    const double a = y[k] - target, b = y[k + 1] - target;
    if (a == 0.0) return c[k].kc;
    if ((a < 0.0) != (b < 0.0) || b == 0.0) return c[k].kc + (c[k + 1].kc - c[k].kc) * a / (a - b);
  }
  if (!c.empty() && y.back() == target) return c.back().kc;
  return std::nullopt;
}
}  // namespace

KcMatch match_kc(const std::vector<AngleAtKc>& curve, double measured) {
  if (curve.size() < 2)
    throw Error("k_c match: at least two k_c values are needed (got " + std::to_string(curve.size()) + ")");
  std::vector<double> mean, high, low;
  for (const AngleAtKc& a : curve) {
    mean.push_back(a.mean());
    high.push_back(a.mean() + a.sd());
    low.push_back(a.mean() - a.sd());
  }
  const std::optional<double> kc = first_reach(curve, mean, measured);
  if (!kc) {
    const auto [lo, hi] = std::minmax_element(mean.begin(), mean.end());
    throw Error("measured angle " + exact(measured) + " deg is outside the heap test's range, " +
                exact(std::round(*lo * 100) / 100) + " to " + exact(std::round(*hi * 100) / 100) + " deg over k_c " +
                exact(curve.front().kc / 1e3) + " to " + exact(curve.back().kc / 1e3) + " kJ/m^3: widen --kc");
  }
  return {*kc, first_reach(curve, high, measured), first_reach(curve, low, measured)};
}

}  // namespace tpms::calibration
