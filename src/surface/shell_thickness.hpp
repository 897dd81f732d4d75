#pragma once
// Local thickness of a shell, measured over the surface f = 0: at each sample point, the
// length of the normal line through it that lies inside the wall (first exits on both sides).
#include <functional>
#include <vector>

#include "common/vec3.hpp"
#include "surface/shell.hpp"
#include "surface/surface_samples.hpp"

namespace tpms::surface {

struct ThicknessStats {
  double min = 0.0, mean = 0.0, max = 0.0;  // m; mean is area-weighted
  std::size_t samples = 0;
};

// Distance from p along unit direction d to the first point where `field` (negative at p)
// becomes ≥ 0: marched in steps of `step`, then bisected; `limit` if none is found before.
double first_exit_along(const std::function<double(const Vec3&)>& field, const Vec3& p, const Vec3& d, double step,
                        double limit);

// Per-sample thickness (m), in the order of `samples`.
std::vector<double> local_thickness(const Shell& shell, const std::vector<SurfaceSample>& samples);

ThicknessStats thickness_stats(const std::vector<double>& thickness, const std::vector<SurfaceSample>& samples);

}  // namespace tpms::surface
