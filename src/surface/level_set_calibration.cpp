#include "surface/level_set_calibration.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "common/error.hpp"
#include "common/named_values.hpp"
#include "surface/shell_thickness.hpp"
#include "surface/surface_samples.hpp"

namespace tpms::surface {

namespace {
constexpr std::array<NamedValue<Calibration>, 2> kCalibrations = {
    {{Calibration::Paper, "paper"}, {Calibration::MeanThickness, "mean-thickness"}}};
}  // namespace

std::string_view calibration_name(Calibration c) { return name_of(kCalibrations, c); }
Calibration parse_calibration(const std::string& name) { return value_named(kCalibrations, name, "calibration"); }

std::optional<LevelSetLevels> paper_levels(TpmsType type, double cell_size, double thickness) {
  const double s = std::sin(std::numbers::pi * thickness / cell_size);                           // sin(nπd_p/(2a))
  if (type == TpmsType::SchwarzP) return LevelSetLevels{s, -s};                                  // (A3), (A4)
  if (type == TpmsType::Gyroid) return LevelSetLevels{-std::sqrt(2.0) * s, std::sqrt(2.0) * s};  // (B4), (B5)
  return std::nullopt;
}

namespace {

// Area-weighted mean distance from f = 0 along ±n to the level `level` (same sign as side).
double mean_offset(const Tpms& tpms, const std::vector<SurfaceSample>& samples, double level, double step) {
  const double side = level > 0.0 ? 1.0 : -1.0;
  const auto field = [&](const Vec3& x) { return side * (tpms.value(x) - level); };
  const double limit = 0.5 * tpms.cell_size();
  std::vector<double> offset(samples.size());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < samples.size(); ++i) {
    offset[i] = first_exit_along(field, samples[i].point, side * samples[i].normal, step, limit);
  }
  double weighted = 0.0, area = 0.0;  // summed in a fixed order: same bits for any thread count
  for (std::size_t i = 0; i < samples.size(); ++i) {
    weighted += offset[i] * samples[i].area;
    area += samples[i].area;
  }
  return weighted / area;
}

// The level (sign `side`) whose mean offset is `target`, by bisection on a bracket.
double solve_level(const Tpms& tpms, const std::vector<SurfaceSample>& samples, double side, double target,
                   double step) {
  double mean_gradient = 0.0, area = 0.0;
  for (const SurfaceSample& s : samples) {
    Vec3 g;
    tpms.value_and_gradient(s.point, g);
    mean_gradient += g.norm() * s.area;
    area += s.area;
  }
  mean_gradient /= area;
  double lo = 0.0;
  double hi = 2.0 * target * mean_gradient;  // twice the first-order guess |∇f|·t/2
  for (int it = 0; mean_offset(tpms, samples, side * hi, step) < target; ++it) {
    lo = hi;
    hi *= 1.5;
    if (it > 20)
      throw Error("thickness " + std::to_string(target * 2e6) +
                  " um cannot be reached by a level-set band of this cell");
  }
  while (hi - lo > 1e-6 * hi) {
    const double mid = 0.5 * (lo + hi);
    if (mean_offset(tpms, samples, side * mid, step) < target) lo = mid;
    else hi = mid;
  }
  return side * 0.5 * (lo + hi);
}

}  // namespace

LevelSetLevels mean_thickness_levels(const Tpms& tpms, double thickness, const Box& box, double spacing) {
  const std::vector<SurfaceSample> samples = sample_surface(tpms, 0.0, box, spacing);
  if (samples.empty()) throw Error("no surface f = 0 inside the box to calibrate on");
  const double step = thickness / 16.0;
  return {solve_level(tpms, samples, +1.0, 0.5 * thickness, step),
          solve_level(tpms, samples, -1.0, 0.5 * thickness, step)};
}

}  // namespace tpms::surface
