#pragma once
// The contact law assembled from its slots (PHYSICS.md §2): Hertz normal, history tangential, a
// cohesion slot and a rolling slot chosen at compile time, so an absent effect costs nothing.
// One function for a sphere–sphere contact, one for a sphere–wall contact; a frozen particle
// is a sphere partner with zero velocity and infinite mass (LIGGGHTS `fix freeze`). Written
// once over the number type T: double for one contact, Lanes or FloatLanes for several side
// by side.
#include "dem/cdt_rolling.hpp"
#include "dem/contact_constants.hpp"
#include "dem/hertz_normal.hpp"
#include "dem/history_tangential.hpp"
#include "dem/lane_vec3.hpp"
#include "dem/sjkr_cohesion.hpp"

namespace tpms::dem {

template <class T>
struct ContactForce {
  V3<T> force;  // on i; j receives −force
  V3<T> torque_i;
  V3<T> torque_j;  // zero for a wall
};

// What the Coulomb cap sees is the cohesion slot's choice (sjkr_cohesion.hpp): with
// SjkrCohesion the Hertz force with its damping and not the SJKR force, as LIGGGHTS 3.8.0 by
// default (cohesion_model_sjkr.h adds the cohesive force to the force the tangential model
// caps only with `tangential_reduce on`; its documentation says the opposite); with
// SjkrNetCapCohesion both, as 3.8.0 with `tangential_reduce on` and 3.0.3-3.3.1 always.
// Measured on a loaded cohesive pair, test SjkrCoulombCapVsLiggghts.

template <class Cohesion, class Rolling>
struct ContactLaw {
  using cohesion = Cohesion;
  using rolling = Rolling;

  // The normal force, Hertz with damping and, with cohesion, −k_c A along n (A = area(slot),
  // a generic callable so that a law without cohesion never names an area), into
  // force, then the tangential force capped by μ times what the cohesion slot lets the cap
  // see, added to force and returned (for its torque).
  template <class T, class Area>
  static V3<T> normal_and_friction(const ContactConstants& c, const HertzNormal<T>& hn, Area&& area, const V3<T>& n,
                                   const V3<T>& vtr, double dt, bool update, V3<T>& shear, V3<T>& force) {
    force = hn.force * n;
    T cap_force = hn.force;
    if constexpr (Cohesion::active) {
      const T cohesive = scalar_of<T>(-c.cohesion) * area(Cohesion{});
      force += cohesive * n;
      if constexpr (Cohesion::cap_sees_cohesion) cap_force = hn.force + cohesive;
    }
    const V3<T> ft = history_tangential(shear, vtr, n, hn.kt, hn.gamma_t, cap_force, c.friction, dt, update);
    force += ft;
    return ft;
  }

  // delta = x_i − x_j, r = |delta| < R_i + R_j, overlap = (R_i + R_j) − r (formed by the
  // caller in double, docs/DESIGN.md "Precision"); reff = R*, sqrt_meff = √m* (m* = m_i if j is
  // frozen).
  template <class T>
  static ContactForce<T> sphere(const ContactConstants& c, double dt, bool update, const V3<T>& delta, T r, T overlap,
                                T ri, T rj, T reff, T sqrt_meff, const V3<T>& vi, const V3<T>& vj, const V3<T>& wi,
                                const V3<T>& wj, V3<T>& shear) {
    using S = scalar_of<T>;
    const T rinv = S(1) / r;
    const V3<T> n = delta * rinv;
    const V3<T> vr = vi - vj;
    const T vn = dot(vr, n);
    const V3<T> vt = vr - vn * n;
    // Lever arms to the contact point, R − δ/2 as in LIGGGHTS surface_model_default.h.
    const T cri = ri - S(0.5) * overlap;
    const T crj = rj - S(0.5) * overlap;
    const V3<T> wr = (cri * wi + crj * wj) * rinv;
    const V3<T> vtr = vt - cross(wr, delta);
    const HertzNormal<T> hn = hertz_normal(c, overlap, reff, sqrt_meff, vn);
    ContactForce<T> out;
    const V3<T> ft = normal_and_friction(
        c, hn, [&](auto slot) { return decltype(slot)::pair_area(r, ri, rj, overlap); }, n, vtr, dt, update, shear,
        out.force);
    const V3<T> tor = cross(n, ft);
    out.torque_i = -cri * tor;
    out.torque_j = -crj * tor;
    if constexpr (Rolling::active) {
      const V3<T> t = Rolling::torque(wi - wj, n, c.rolling_friction, hn.kn, overlap, reff);
      out.torque_i -= t;
      out.torque_j += t;
    }
    return out;
  }

  // A static wall of the particle's material, infinite radius and mass (PHYSICS.md §2): n the unit
  // wall normal at the particle, pointing from the wall to the centre; distance φ < R_i.
  template <class T>
  static ContactForce<T> wall(const ContactConstants& c, double dt, bool update, const V3<T>& n, T distance, T ri,
                              T sqrt_mi, const V3<T>& vi, const V3<T>& wi, V3<T>& shear) {
    using S = scalar_of<T>;
    const T r = distance;
    const T rinv = S(1) / r;
    const V3<T> delta = n * r;
    const T vn = dot(vi, n);
    const V3<T> vt = vi - vn * n;
    const T overlap = ri - r;
    const T cr = ri - S(0.5) * overlap;
    const V3<T> wr = cr * wi * rinv;
    const V3<T> vtr = vt - cross(wr, delta);
    const HertzNormal<T> hn = hertz_normal(c, overlap, ri, sqrt_mi, vn);
    ContactForce<T> out;
    const V3<T> ft = normal_and_friction(
        c, hn, [&](auto slot) { return decltype(slot)::wall_area(r, ri); }, n, vtr, dt, update, shear, out.force);
    out.torque_i = -cr * cross(n, ft);
    const T zero = broadcast<T>(0.0);
    out.torque_j = V3<T>{zero, zero, zero};
    if constexpr (Rolling::active) {
      out.torque_i -= Rolling::torque(wi, n, c.rolling_friction, hn.kn, overlap, ri);
    }
    return out;
  }
};

}  // namespace tpms::dem
