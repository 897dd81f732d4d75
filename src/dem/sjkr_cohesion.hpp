#pragma once
// Cohesion slot: none, or SJKR, an attractive normal force k_c·A while the spheres overlap,
// A the area of the lens where they intersect (SPEC §2, LIGGGHTS cohesion_model_sjkr.h).
// T: double or Lanes (lanes.hpp).
#include <numbers>

namespace tpms::dem {

struct NoCohesion {
  static constexpr bool active = false;
};

struct SjkrCohesion {
  static constexpr bool active = true;
  // r: centre distance; the general two-sphere lens area, π(2R*δ − δ²/4) for equal spheres.
  template <class T>
  static T pair_area(T r, T ri, T rj) {
    return -std::numbers::pi / 4 * ((r - ri - rj) * (r + ri - rj) * (r - ri + rj) * (r + ri + rj)) /
           (r * r);
  }
  // r: distance from the centre to the wall; the sphere–plane cap π(R² − φ²).
  template <class T>
  static T wall_area(T r, T ri) {
    return (ri * ri - r * r) * std::numbers::pi;
  }
};

}  // namespace tpms::dem
