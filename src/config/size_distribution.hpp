#pragma once
// The powder's size distribution (PHYSICS.md §5.1, "A size distribution"): what a datasheet
// gives, by volume (laser diffraction reports D10/D50/D90 of the volume distribution, a sieve
// analysis mass fractions), either
//   - a log-normal fitted to D10, D50 and D90, truncated to [d_min, d_max], or
//   - a table of sizes and the volume fraction of each.
// A bed draws its spheres' diameters from it independently, by number: a sphere of diameter d
// is drawn with weight f_V(d)/d³ (so many small spheres carry little volume).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tpms::config {

class SizeDistribution {
 public:
  // The log-normal by volume, ln d ~ N(μ, σ²), fitted to the three quantiles by least squares
  // on ln D against the normal quantiles z = ∓1.2816, 0: μ is the mean of ln D10, ln D50,
  // ln D90 and σ = (ln D90 − ln D10) / (2 · 1.2816). Truncated at d_min and d_max (none: the
  // fitted D1 and D99 by volume). Throws Error naming the bad value and what is allowed.
  static SizeDistribution log_normal(double d10, double d50, double d90, std::optional<double> d_min = std::nullopt,
                                     std::optional<double> d_max = std::nullopt);
  // Discrete sizes (diameters, m, increasing) with the volume fraction of each (≥ 0, summing
  // to 1 within 1e-6; then scaled to sum to 1). Throws Error naming the bad value and what is
  // allowed.
  static SizeDistribution table(std::vector<double> sizes, std::vector<double> volume_fractions);

  bool is_table() const { return !sizes_.empty(); }
  // The values given (the fit's inputs, or the table).
  double d10() const { return d10_; }
  double d50() const { return d50_; }
  double d90() const { return d90_; }
  const std::vector<double>& sizes() const { return sizes_; }
  const std::vector<double>& volume_fractions() const { return fractions_; }
  double mu() const { return mu_; }        // the fit: ln of the volume median (m)
  double sigma() const { return sigma_; }  // the fit: standard deviation of ln d
  double d_min() const { return d_min_; }
  double d_max() const { return d_max_; }
  // The reference diameter d_p every "in d_p" of the project is measured in: the volume
  // median of the distribution as used (truncated), D50 by volume.
  double reference_diameter() const;

  // Spheres per m³ of solid: how many spheres a volume V of powder at packing fraction φ holds
  // is φ V times this.
  double spheres_per_volume() const;
  // The fraction of the powder's volume (number) in spheres of diameter ≤ d.
  double volume_cdf(double d) const;
  double number_cdf(double d) const;
  // The diameter of sphere `index` of a bed from `seed`: the number distribution's quantile at a
  // uniform draw of (seed, index), so the same for any thread count or order.
  double draw(std::uint64_t seed, std::uint64_t index) const;

 private:
  SizeDistribution() = default;
  double number_quantile(double u) const;

  double d10_ = 0.0, d50_ = 0.0, d90_ = 0.0, mu_ = 0.0, sigma_ = 0.0, d_min_ = 0.0, d_max_ = 0.0;
  std::vector<double> sizes_, fractions_, number_cdf_;  // table: cumulative number fraction per size
};

// The diameter below which a fraction q of the spheres' volume lies (D10 of a bed: q = 0.1).
double volume_quantile(std::vector<double> diameters, double q);

}  // namespace tpms::config
