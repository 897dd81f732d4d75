#pragma once
// The contact law assembled from its slots (SPEC §2): Hertz normal, history tangential, a
// cohesion slot and a rolling slot chosen at compile time, so an absent effect costs nothing.
// One function for a sphere–sphere contact, one for a sphere–wall contact; a frozen particle
// is a sphere partner with zero velocity and infinite mass (LIGGGHTS `fix freeze`).
#include <cmath>

#include "common/vec3.hpp"
#include "dem/cdt_rolling.hpp"
#include "dem/contact_constants.hpp"
#include "dem/hertz_normal.hpp"
#include "dem/history_tangential.hpp"
#include "dem/sjkr_cohesion.hpp"

namespace tpms::dem {

struct ContactForce {
  Vec3 force;     // on i; j receives −force
  Vec3 torque_i;
  Vec3 torque_j;  // zero for a wall
};

// The Coulomb cap sees the Hertz force with its damping and NOT the SJKR force: LIGGGHTS
// 3.8.0 cohesion_model_sjkr.h adds the cohesive force to the force the tangential model caps
// only with `tangential_reduce on`, which is off by default (its documentation says the
// opposite). Measured on a loaded cohesive pair, test SjkrCoulombCapVsLiggghts.

template <class Cohesion, class Rolling>
struct ContactLaw {
  using cohesion = Cohesion;
  using rolling = Rolling;

  // delta = x_i − x_j, r = |delta| < R_i + R_j; reff = R*, sqrt_meff = √m* (m* = m_i if j is
  // frozen).
  static ContactForce sphere(const ContactConstants& c, double dt, bool update, const Vec3& delta,
                             double r, double ri, double rj, double reff, double sqrt_meff,
                             const Vec3& vi, const Vec3& vj, const Vec3& wi, const Vec3& wj,
                             Vec3& shear) {
    const double rinv = 1.0 / r;
    const Vec3 n = delta * rinv;
    const Vec3 vr = vi - vj;
    const double vn = vr.dot(n);
    const Vec3 vt = vr - vn * n;
    const double overlap = (ri + rj) - r;
    // Lever arms to the contact point, R − δ/2 as in LIGGGHTS surface_model_default.h.
    const double cri = ri - 0.5 * overlap;
    const double crj = rj - 0.5 * overlap;
    const Vec3 wr = (cri * wi + crj * wj) * rinv;
    const Vec3 vtr = vt - wr.cross(delta);
    const HertzNormal hn = hertz_normal(c, overlap, reff, sqrt_meff, vn);
    ContactForce out;
    out.force = hn.force * n;
    if constexpr (Cohesion::active) out.force += (-c.cohesion * Cohesion::pair_area(r, ri, rj)) * n;
    const Vec3 ft =
        history_tangential(shear, vtr, n, hn.kt, hn.gamma_t, hn.force, c.friction, dt, update);
    out.force += ft;
    const Vec3 tor = n.cross(ft);
    out.torque_i = -cri * tor;
    out.torque_j = -crj * tor;
    if constexpr (Rolling::active) {
      const Vec3 t = Rolling::torque(wi - wj, n, c.rolling_friction, hn.kn, overlap, reff);
      out.torque_i -= t;
      out.torque_j += t;
    }
    return out;
  }

  // A static wall of the particle's material, infinite radius and mass (SPEC §2): n the unit
  // wall normal at the particle, pointing from the wall to the centre; distance φ < R_i.
  static ContactForce wall(const ContactConstants& c, double dt, bool update, const Vec3& n,
                           double distance, double ri, double mi, const Vec3& vi, const Vec3& wi,
                           Vec3& shear) {
    const double r = distance;
    const double rinv = 1.0 / r;
    const Vec3 delta = n * r;
    const double vn = vi.dot(n);
    const Vec3 vt = vi - vn * n;
    const double overlap = ri - r;
    const double cr = ri - 0.5 * overlap;
    const Vec3 wr = cr * wi * rinv;
    const Vec3 vtr = vt - wr.cross(delta);
    const HertzNormal hn = hertz_normal(c, overlap, ri, std::sqrt(mi), vn);
    ContactForce out;
    out.force = hn.force * n;
    if constexpr (Cohesion::active) out.force += (-c.cohesion * Cohesion::wall_area(r, ri)) * n;
    const Vec3 ft =
        history_tangential(shear, vtr, n, hn.kt, hn.gamma_t, hn.force, c.friction, dt, update);
    out.force += ft;
    out.torque_i = -cr * n.cross(ft);
    out.torque_j = Vec3::Zero();
    if constexpr (Rolling::active) {
      out.torque_i -= Rolling::torque(wi, n, c.rolling_friction, hn.kn, overlap, ri);
    }
    return out;
  }
};

}  // namespace tpms::dem
