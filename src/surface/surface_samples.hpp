#pragma once
// Points spread over the surface {f = level} inside a box, each standing for a known patch
// of area (Cauchy–Crofton: a crossing of a line of cross-section h² with a surface of unit
// normal n stands for h² / (|n_x| + |n_y| + |n_z|) of area when all three axes are used).
#include <vector>

#include "common/vec3.hpp"
#include "surface/box.hpp"
#include "surface/tpms.hpp"

namespace tpms::surface {

struct SurfaceSample {
  Vec3 point;
  Vec3 normal;  // unit, along ∇f
  double area;  // m²
};

std::vector<SurfaceSample> sample_surface(const Tpms& tpms, double level, const Box& box, double spacing);

double total_area(const std::vector<SurfaceSample>& samples);

}  // namespace tpms::surface
