#include "surface/shell_thickness.hpp"

#include <algorithm>
#include <limits>

namespace tpms::surface {

double first_exit_along(const std::function<double(const Vec3&)>& field, const Vec3& p, const Vec3& d, double step,
                        double limit) {
  double inside = 0.0;
  double s = step;
  while (s < limit && field(p + s * d) < 0.0) {
    inside = s;
    s += step;
  }
  if (s >= limit) return limit;
  double outside = s;
  const double tolerance = 1e-6 * step;
  while (outside - inside > tolerance) {
    const double m = 0.5 * (inside + outside);
    if (field(p + m * d) < 0.0) inside = m;
    else outside = m;
  }
  return 0.5 * (inside + outside);
}

std::vector<double> local_thickness(const Shell& shell, const std::vector<SurfaceSample>& samples) {
  const double step = shell.nominal_thickness() / 16.0;
  const double limit = 0.5 * shell.tpms().cell_size();
  const auto g = [&](const Vec3& x) { return shell.wall_field(x); };
  std::vector<double> thickness(samples.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const SurfaceSample& s = samples[i];
    thickness[i] =
        first_exit_along(g, s.point, s.normal, step, limit) + first_exit_along(g, s.point, -s.normal, step, limit);
  }
  return thickness;
}

ThicknessStats thickness_stats(const std::vector<double>& thickness, const std::vector<SurfaceSample>& samples) {
  ThicknessStats stats;
  stats.samples = thickness.size();
  if (thickness.empty()) return stats;
  stats.min = std::numeric_limits<double>::infinity();
  double weighted = 0.0, area = 0.0;
  for (std::size_t i = 0; i < thickness.size(); ++i) {
    stats.min = std::min(stats.min, thickness[i]);
    stats.max = std::max(stats.max, thickness[i]);
    weighted += thickness[i] * samples[i].area;
    area += samples[i].area;
  }
  stats.mean = weighted / area;
  return stats;
}

}  // namespace tpms::surface
