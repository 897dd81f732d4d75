#pragma once
// The angle of a heap on a base disk (PHYSICS.md §8): the base is cut into rings one d_p wide
// and each ring into sectors about one d_p long (at least kMinSectors), so every patch has
// about the same area and holds about as many spheres (otherwise the wider outer patches,
// with more spheres to pick the highest from, would read closer to the surface and flatten
// the slope); the heap's surface over a patch is the top of its highest sphere, and each
// ring's height the median over its patches (so one sphere perched on the heap or a gap does
// not set it);
// the angle is that of the least-squares line through the rings' heights between
// kFitFrom and kFitTo of the base radius (clear of the apex and of the rim, where the slope
// rounds off).
#include <cstddef>
#include <vector>

#include "common/vec3.hpp"

namespace tpms::calibration {

inline constexpr int kMinSectors = 6;
inline constexpr double kFitFrom = 0.25, kFitTo = 0.85;

struct HeapAngle {
  double degrees = 0.0;     // arctan of the fitted slope
  double apex = 0.0;        // the innermost ring's height above the base (m)
  std::size_t spheres = 0;  // spheres on the base (centre above −R, within the base radius)
  int rings = 0;            // rings in the fit
};

// The heap of spheres (centres x, radii r) on the base disk of radius base_radius about the z
// axis, the base's top at z = 0; rings are d_p wide. Throws Error when fewer than three rings
// in the fit range have spheres in at least half the sectors (no heap to measure).
HeapAngle heap_angle(const std::vector<Vec3>& x, const std::vector<double>& r, double base_radius, double d_p);

}  // namespace tpms::calibration
