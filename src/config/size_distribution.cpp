#include "config/size_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "common/splitmix.hpp"
#include "common/units.hpp"

namespace tpms::config {
namespace {

constexpr double kZ10 = 1.2815515655446004;  // the standard normal's 90 % quantile
constexpr double kZ01 = 2.3263478740408408;  // its 99 % quantile

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }


// The x in [lo, hi] where the increasing f reaches target, to the last bit of x.
template <class F>
double solve_increasing(F f, double target, double lo, double hi) {
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (f(mid) < target ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

SizeDistribution SizeDistribution::log_normal(double d10, double d50, double d90, std::optional<double> d_min,
                                              std::optional<double> d_max) {
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(d10)) throw Error("bed.d10 = " + um_text(d10) + " is not allowed (allowed: a positive length)");
  if (!positive(d50)) throw Error("bed.d50 = " + um_text(d50) + " is not allowed (allowed: a positive length)");
  if (!positive(d90)) throw Error("bed.d90 = " + um_text(d90) + " is not allowed (allowed: a positive length)");
  if (!(d10 < d50))
    throw Error("bed.d10 = " + um_text(d10) + " is not allowed (allowed: below bed.d50 = " + um_text(d50) + ")");
  if (!(d50 < d90))
    throw Error("bed.d90 = " + um_text(d90) + " is not allowed (allowed: above bed.d50 = " + um_text(d50) + ")");
  if (d_min && !positive(*d_min))
    throw Error("bed.d_min = " + um_text(*d_min) + " is not allowed (allowed: a positive length below bed.d50)");
  if (d_max && !positive(*d_max))
    throw Error("bed.d_max = " + um_text(*d_max) + " is not allowed (allowed: a length above bed.d50)");
  SizeDistribution s;
  s.d10_ = d10, s.d50_ = d50, s.d90_ = d90;
  s.mu_ = (std::log(d10) + std::log(d50) + std::log(d90)) / 3.0;
  s.sigma_ = (std::log(d90) - std::log(d10)) / (2.0 * kZ10);
  s.d_min_ = d_min ? *d_min : std::exp(s.mu_ - kZ01 * s.sigma_);
  s.d_max_ = d_max ? *d_max : std::exp(s.mu_ + kZ01 * s.sigma_);
  if (!(s.d_min_ < d50))
    throw Error("bed.d_min = " + um_text(s.d_min_) + " is not allowed (allowed: below bed.d50 = " + um_text(d50) + ")");
  if (!(s.d_max_ > d50))
    throw Error("bed.d_max = " + um_text(s.d_max_) + " is not allowed (allowed: above bed.d50 = " + um_text(d50) + ")");
  return s;
}

SizeDistribution SizeDistribution::table(std::vector<double> sizes, std::vector<double> fractions) {
  if (sizes.empty()) throw Error("bed.sizes is empty (allowed: one or more diameters)");
  if (sizes.size() != fractions.size())
    throw Error("bed.fractions has " + std::to_string(fractions.size()) + " values for " +
                std::to_string(sizes.size()) + " sizes (allowed: one volume fraction per size)");
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    if (!(sizes[k] > 0.0 && std::isfinite(sizes[k])))
      throw Error("bed.sizes[" + std::to_string(k) + "] = " + um_text(sizes[k]) +
                  " is not allowed (allowed: a positive length)");
    if (k > 0 && !(sizes[k] > sizes[k - 1]))
      throw Error("bed.sizes[" + std::to_string(k) + "] = " + um_text(sizes[k]) +
                  " is not allowed (allowed: above the size before it, " + um_text(sizes[k - 1]) + ")");
    if (!(fractions[k] >= 0.0 && fractions[k] <= 1.0))
      throw Error("bed.fractions[" + std::to_string(k) + "] = " + exact(fractions[k]) +
                  " is not allowed (allowed: 0 to 1)");
  }
  const double total = std::accumulate(fractions.begin(), fractions.end(), 0.0);
  if (std::abs(total - 1.0) > 1e-6)
    throw Error("bed.fractions sum to " + exact(total) + " (allowed: volume fractions that sum to 1)");
  SizeDistribution s;
  s.sizes_ = std::move(sizes);
  s.fractions_ = std::move(fractions);
  for (double& f : s.fractions_) f /= total;
  std::size_t first = 0, last = s.sizes_.size() - 1;
  while (s.fractions_[first] == 0.0) ++first;
  while (s.fractions_[last] == 0.0) --last;
  s.d_min_ = s.sizes_[first];
  s.d_max_ = s.sizes_[last];
  double number = 0.0;
  for (std::size_t k = 0; k < s.sizes_.size(); ++k) number += s.fractions_[k] / std::pow(s.sizes_[k], 3);
  double cumulative = 0.0;
  for (std::size_t k = 0; k < s.sizes_.size(); ++k) {
    cumulative += s.fractions_[k] / std::pow(s.sizes_[k], 3) / number;
    s.number_cdf_.push_back(k >= last ? 1.0 : cumulative);
  }
  return s;
}

double SizeDistribution::volume_cdf(double d) const {
  if (is_table()) {
    double sum = 0.0;
    for (std::size_t k = 0; k < sizes_.size() && sizes_[k] <= d; ++k) sum += fractions_[k];
    return std::min(1.0, sum);
  }
  if (d <= d_min_) return 0.0;
  if (d >= d_max_) return 1.0;
  const double a = normal_cdf((std::log(d_min_) - mu_) / sigma_), b = normal_cdf((std::log(d_max_) - mu_) / sigma_);
  return (normal_cdf((std::log(d) - mu_) / sigma_) - a) / (b - a);
}

double SizeDistribution::number_cdf(double d) const {
  if (is_table()) {
    double cdf = 0.0;
    for (std::size_t k = 0; k < sizes_.size() && sizes_[k] <= d; ++k) cdf = number_cdf_[k];
    return cdf;
  }
  if (d <= d_min_) return 0.0;
  if (d >= d_max_) return 1.0;
  // Weighting the volume density by d⁻³ shifts the normal of ln d by −3σ², its width unchanged.
  const double mu_n = mu_ - 3.0 * sigma_ * sigma_;
  const double a = normal_cdf((std::log(d_min_) - mu_n) / sigma_), b = normal_cdf((std::log(d_max_) - mu_n) / sigma_);
  return (normal_cdf((std::log(d) - mu_n) / sigma_) - a) / (b - a);
}

double SizeDistribution::spheres_per_volume() const {
  // E_V[1 / (π d³ / 6)]: over the table's sizes, or over ln d in 4 000 steps of the truncated
  // volume density.
  double sum = 0.0;
  if (is_table()) {
    for (std::size_t k = 0; k < sizes_.size(); ++k) sum += fractions_[k] / std::pow(sizes_[k], 3);
  } else {
    const int n = 4000;
    const double lo = std::log(d_min_), hi = std::log(d_max_), h = (hi - lo) / n;
    for (int k = 0; k < n; ++k) {
      const double x0 = lo + k * h;
      sum += (volume_cdf(std::exp(x0 + h)) - volume_cdf(std::exp(x0))) * std::exp(-3.0 * (x0 + 0.5 * h));
    }
  }
  return 6.0 / std::numbers::pi * sum;
}

double SizeDistribution::reference_diameter() const {
  if (is_table()) {
    double sum = 0.0;
    for (std::size_t k = 0; k < sizes_.size(); ++k)
      if ((sum += fractions_[k]) >= 0.5) return sizes_[k];
    return d_max_;
  }
  const double x =
      solve_increasing([&](double x) { return volume_cdf(std::exp(x)); }, 0.5, std::log(d_min_), std::log(d_max_));
  return std::exp(x);
}

double SizeDistribution::number_quantile(double u) const {
  if (is_table()) {
    const auto k = std::upper_bound(number_cdf_.begin(), number_cdf_.end(), u) - number_cdf_.begin();
    return sizes_[std::min<std::size_t>(k, sizes_.size() - 1)];
  }
  const double x =
      solve_increasing([&](double x) { return number_cdf(std::exp(x)); }, u, std::log(d_min_), std::log(d_max_));
  return std::clamp(std::exp(x), d_min_, d_max_);
}

double SizeDistribution::draw(std::uint64_t seed, std::uint64_t index) const {
  return number_quantile(unit_interval(splitmix64(seed ^ splitmix64(index))));
}

double volume_quantile(std::vector<double> diameters, double q) {
  if (diameters.empty()) return 0.0;
  std::sort(diameters.begin(), diameters.end());
  double total = 0.0;
  for (const double d : diameters) total += d * d * d;
  double below = 0.0;
  for (const double d : diameters)
    if ((below += d * d * d) >= q * total) return d;
  return diameters.back();
}

}  // namespace tpms::config
