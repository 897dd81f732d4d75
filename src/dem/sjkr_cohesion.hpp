#pragma once
// Cohesion slot: none, or SJKR, an attractive normal force k_c·A while the spheres overlap,
// A the area of the lens where they intersect (PHYSICS.md §2, LIGGGHTS cohesion_model_sjkr.h).
// Whether the Coulomb cap sees that force (material.hpp, CoulombCap) is part of the slot, so
// it is chosen with the kernel, not per pair. T: double, Lanes or FloatLanes (lanes.hpp).
#include <numbers>
#include <type_traits>

#include "dem/lanes.hpp"
#include "dem/material.hpp"

namespace tpms::dem {

struct NoCohesion {
  static constexpr bool active = false;
  static constexpr bool cap_sees_cohesion = false;
};

template <CoulombCap kCap>
struct Sjkr {
  static constexpr bool active = true;
  // The cap of history_tangential takes F_n + (−k_c A) (LIGGGHTS' sidata.Fn += Fn_coh).
  static constexpr bool cap_sees_cohesion = kCap == CoulombCap::Net;
  // r: centre distance, overlap = R_i + R_j − r as the kernel formed it in double; the
  // general two-sphere lens area, π(2R*δ − δ²/4) for equal spheres. In single precision its
  // first factor r − R_i − R_j is taken as −overlap: formed in float it would lose the
  // overlap's digits to the radii's (docs/DESIGN.md "Precision").
  template <class T>
  static T pair_area(T r, T ri, T rj, T overlap) {
    using S = scalar_of<T>;
    T first;
    if constexpr (std::is_same_v<S, float>) first = -overlap;
    else first = r - ri - rj;
    return S(-std::numbers::pi / 4) * (first * (r + ri - rj) * (r - ri + rj) * (r + ri + rj)) / (r * r);
  }
  // r: distance from the centre to the wall; the sphere–plane cap π(R² − φ²).
  template <class T>
  static T wall_area(T r, T ri) {
    return (ri * ri - r * r) * scalar_of<T>(std::numbers::pi);
  }
};

using SjkrCohesion = Sjkr<CoulombCap::Repulsive>;  // the cap sees the Hertz force only
using SjkrNetCapCohesion = Sjkr<CoulombCap::Net>;  // the cap sees Hertz + SJKR

}  // namespace tpms::dem
