#include "surface/level_set_distance.hpp"

#include <cmath>

namespace tpms::surface {
namespace {

// Newton steps along the gradient onto {f = c}; returns the unit normal at the end point.
Vec3 project_onto_level_set(const Tpms& tpms, double level, Vec3& p, double tolerance) {
  Vec3 g;
  for (int it = 0; it < 60; ++it) {
    const double residual = tpms.value_and_gradient(p, g) - level;
    const double g2 = g.squaredNorm();
    if (g2 == 0.0) {  // a critical point of f: step off it in a fixed direction
      p += Vec3(tolerance, 0.7 * tolerance, 0.3 * tolerance);
      continue;
    }
    const Vec3 step = (residual / g2) * g;
    p -= step;
    if (step.norm() < tolerance) break;
  }
  tpms.value_and_gradient(p, g);
  return g.normalized();
}

}  // namespace

LevelSetDistance distance_to_level_set(const Tpms& tpms, double level, const Vec3& x, double cutoff,
                                       const Vec3* start) {
  Vec3 g;
  const double offset = tpms.value_and_gradient(x, g) - level;
  const double sign = offset < 0.0 ? -1.0 : 1.0;
  // The smallest r at which the Taylor bound allows f to reach the level: |d| ≥ r.
  const double G = g.norm(), H = tpms.hessian_bound();
  const double bound = 2.0 * std::abs(offset) / (G + std::sqrt(G * G + 2.0 * H * std::abs(offset)));
  if (bound >= cutoff) return {sign * bound, x, false};

  // Alternate projection onto the level set with a slide along its tangent plane until the
  // offset x − p is normal to the surface: p is then the foot of the perpendicular. A plain
  // slide converges like (κd)^k for curvature κ along it; scaling it by 1/(1 + κ·(x − p)·n),
  // κ estimated from the previous slide, makes the iteration nearly exact on curved parts.
  // The distance is stationary in the foot's tangential position (an error ε there changes it
  // by ~ε²/d), so the slide stops at 1e-7 L while projections (quadratic) go to 1e-9 L.
  const double projection_tolerance = 1e-9 * tpms.cell_size();
  const double slide_tolerance = 1e-7 * tpms.cell_size();
  Vec3 p = (start && (*start - x).norm() < cutoff) ? *start : x;
  Vec3 n = project_onto_level_set(tpms, level, p, projection_tolerance);
  Vec3 previous_p = p, previous_n = n;
  bool have_previous = false;
  for (int it = 0; it < 100; ++it) {
    const Vec3 r = x - p;
    const double normal_part = r.dot(n);
    const Vec3 tangential = r - normal_part * n;
    const double length = tangential.norm();
    if (length < slide_tolerance) break;
    double scale = 1.0;
    if (have_previous) {
      const Vec3 moved = p - previous_p;
      const double step = moved.norm();
      if (step > 0.0 && std::abs(moved.dot(tangential)) > 0.9 * step * length) {
        const double kappa = (n - previous_n).dot(moved) / (step * step);
        scale = 1.0 / std::max(0.25, 1.0 + kappa * normal_part);
      }
    }
    previous_p = p;
    previous_n = n;
    have_previous = true;
    p += scale * tangential;
    n = project_onto_level_set(tpms, level, p, projection_tolerance);
  }
  return {sign * (x - p).norm(), p, true};
}

}  // namespace tpms::surface
