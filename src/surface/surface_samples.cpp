#include "surface/surface_samples.hpp"

#include <cmath>

#include "surface/line_crossings.hpp"

namespace tpms::surface {

std::vector<SurfaceSample> sample_surface(const Tpms& tpms, double level, const Box& box, double spacing) {
  const auto field = [&](const Vec3& x) { return tpms.value(x) - level; };
  const std::vector<LineCrossing> crossings = line_crossings(field, box, spacing, 1e-9 * tpms.cell_size());
  // Cross-section each line of an axis stands for (the grid is rounded to fit the box).
  const Vec3 size = box.size();
  Vec3 cross_section;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    cross_section[axis] =
        size[u] / std::max(1L, std::lround(size[u] / spacing)) * size[v] / std::max(1L, std::lround(size[v] / spacing));
  }
  std::vector<SurfaceSample> samples;
  samples.reserve(crossings.size());
  for (const LineCrossing& c : crossings) {
    Vec3 g;
    tpms.value_and_gradient(c.point, g);
    const Vec3 n = g.normalized();
    const double crossings_per_area = (n.cwiseAbs().array() / cross_section.array()).sum();
    samples.push_back({c.point, n, 1.0 / crossings_per_area});
  }
  return samples;
}

double total_area(const std::vector<SurfaceSample>& samples) {
  double area = 0.0;
  for (const SurfaceSample& s : samples) area += s.area;
  return area;
}

}  // namespace tpms::surface
