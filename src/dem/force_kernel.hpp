#pragma once
// The compiled force kernels (DESIGN "The engine"): one class template over the contact law
// and the presence of walls; a scene picks one instantiation at start (kernel_selection.cpp).
// Pair forces go to a per-pair array and are summed per particle in a fixed order, so the
// result is bit-identical for any thread count.
#include <omp.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <memory>
#include <string>

#include "dem/contact_law.hpp"
#include "dem/engine_state.hpp"

namespace tpms::dem {

class ForceKernel {
 public:
  virtual ~ForceKernel() = default;
  // Sets force and torque of every mobile particle: contacts, walls and gravity.
  // update_history is false only for the set-up evaluation before the first step.
  virtual OverlapBreach compute(EngineState& s, bool update_history) = 0;
  virtual std::string name() const = 0;
};

// The fixed list: cohesion none|SJKR × rolling none|CDT × walls absent|present.
std::unique_ptr<ForceKernel> make_force_kernel(bool cohesion, bool rolling, bool walls);

template <class Law, bool kWalls>
class ContactForces final : public ForceKernel {
 public:
  std::string name() const override {
    return std::string("hertz/history") + (Law::cohesion::active ? "/sjkr" : "") +
           (Law::rolling::active ? "/cdt" : "") + (kWalls ? " + wall fields" : " (particles only)");
  }

  OverlapBreach compute(EngineState& s, bool update) override {
    Particles& P = s.particles;
    PairList& L = s.pairs;
    WallContactList& W = s.wall_contacts;
    const ContactConstants& c = s.law;
    const int n_mobile = static_cast<int>(P.mobile_count());
    const double dt = s.dt, frac = s.max_overlap_fraction;
    long long bad_pair = LLONG_MAX, bad_wall = LLONG_MAX;

#pragma omp parallel num_threads(s.threads) if (n_mobile >= kParallelMin) \
    reduction(min : bad_pair, bad_wall)
    {
      // Each pair once, from its first particle: that particle's share is summed here in
      // pair order, the second's share is stored for the gather below.
#pragma omp for schedule(static)
      for (int i = 0; i < n_mobile; ++i) {
        const Vec3 xi = P.x[i], vi = P.v[i], wi = P.omega[i];
        const double ri = P.radius[i];
        Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
        for (int p = L.row_start[i]; p < L.row_start[i + 1]; ++p) {
          const int j = L.second[p];
          const Vec3 delta = xi - P.x[j];
          const double rsq = delta.squaredNorm();
          const double rj = P.radius[j];
          const double radsum = ri + rj;
          if (rsq >= radsum * radsum) {
            L.shear[p].setZero();  // the contact is open: its history is cleared (SPEC §2)
            L.force_j[p].setZero();
            L.torque_j[p].setZero();
            continue;
          }
          const double r = std::sqrt(rsq);
          const PairList::Geometry g = L.geometry[p];
          const ContactForce cf = Law::sphere(c, dt, update, delta, r, ri, rj, g.reff, g.sqrt_meff,
                                              vi, P.v[j], wi, P.omega[j], L.shear[p]);
          fi += cf.force;
          ti += cf.torque_i;
          L.force_j[p] = -cf.force;
          L.torque_j[p] = cf.torque_j;
          if (radsum - r > frac * std::min(ri, rj)) bad_pair = std::min<long long>(bad_pair, p);
        }
        P.force[i] = fi;
        P.torque[i] = ti;
      }

#pragma omp for schedule(static)
      for (int i = 0; i < n_mobile; ++i) {
        Vec3 f = P.force[i], t = P.torque[i];
        for (int k = L.incident_start[i]; k < L.incident_start[i + 1]; ++k) {
          const int p = L.incident[k];
          f += L.force_j[p];
          t += L.torque_j[p];
        }
        if constexpr (kWalls) {
          auto& samplers = s.samplers[omp_get_thread_num()];
          const double ri = P.radius[i];
          for (int k = W.row_start[i]; k < W.row_start[i + 1]; ++k) {
            const WallSample ws = samplers[W.wall[k]]->sample(P.x[i]);
            const double overlap = ws.resolved ? ri - ws.distance : -1.0;
            W.overlap[k] = overlap;
            if (!(overlap > 0.0)) {
              W.shear[k].setZero();
              W.force[k].setZero();
              continue;
            }
            const ContactForce cf = Law::wall(c, dt, update, ws.normal, ws.distance, ri, P.mass[i],
                                              P.v[i], P.omega[i], W.shear[k]);
            f += cf.force;
            t += cf.torque_i;
            W.force[k] = cf.force;
            W.normal[k] = ws.normal;
            if (overlap > frac * ri) bad_wall = std::min<long long>(bad_wall, k);
          }
        }
        f += P.mass[i] * s.gravity;
        P.force[i] = f;
        P.torque[i] = t;
      }
    }
    return OverlapBreach{bad_pair == LLONG_MAX ? -1 : bad_pair,
                         bad_wall == LLONG_MAX ? -1 : bad_wall};
  }
};

}  // namespace tpms::dem
