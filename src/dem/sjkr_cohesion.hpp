#pragma once
// Cohesion slot: none, or SJKR, an attractive normal force k_c·A while the spheres overlap,
// A the area of the lens where they intersect (SPEC §2, LIGGGHTS cohesion_model_sjkr.h).
#include <numbers>

namespace tpms::dem {

struct NoCohesion {
  static constexpr bool active = false;
};

struct SjkrCohesion {
  static constexpr bool active = true;
  // r: centre distance; the general two-sphere lens area, π(2R*δ − δ²/4) for equal spheres.
  static double pair_area(double r, double ri, double rj) {
    return -std::numbers::pi / 4 * ((r - ri - rj) * (r + ri - rj) * (r - ri + rj) * (r + ri + rj)) /
           (r * r);
  }
  // r: distance from the centre to the wall; the sphere–plane cap π(R² − φ²).
  static double wall_area(double r, double ri) { return (ri * ri - r * r) * std::numbers::pi; }
};

}  // namespace tpms::dem
