#pragma once
// The drift of velocity Verlet, x += Δt v (PHYSICS.md §3; §7 in a rotating part), and what the engine watches as each
// particle moves: how far it went since the last neighbour rebuild (the rebuild trigger), how
// fast it goes (the runaway guard), whether its state is finite, whether it left the removal
// box. Done by the step's first pass or, for every step but a call's first, by the force
// kernel as it completes the particle's force (Kick::CloseOpenDrift): one pass over the
// particles per step instead of two.
#include <algorithm>
#include <cmath>

#include "dem/engine_state.hpp"

namespace tpms::dem {

struct DriftWatch {
  // The two largest squared displacements since the last rebuild (m²): the neighbour lists
  // hold while the two largest displacements together stay within the skin (a pair left out
  // was at least a skin apart, and no two particles have closed it by more than that).
  double max_d2 = 0.0, second_d2 = 0.0;
  double max_v2 = 0.0;          // largest squared speed (m²/s²)
  double probe = 0.0;           // 0 while every drifted position and velocity is finite, else NaN
  long long newly_removed = 0;  // particles that left the removal box in this drift

  void displaced(double d2) {
    if (d2 > max_d2) {
      second_d2 = max_d2;
      max_d2 = d2;
    } else if (d2 > second_d2) {
      second_d2 = d2;
    }
  }
  void merge(const DriftWatch& o) {
    displaced(o.max_d2);
    displaced(o.second_d2);
    max_v2 = std::max(max_v2, o.max_v2);
    probe += o.probe;
    newly_removed += o.newly_removed;
  }
  // Whether some pair or wall contact left out of the lists may touch now.
  bool lists_expired(double skin) const { return std::sqrt(max_d2) + std::sqrt(second_d2) > skin; }
};

// Threads' watches combined in an OpenMP reduction.
// clang-format off
#pragma omp declare reduction(merge_drift : DriftWatch : omp_out.merge(omp_in)) initializer(omp_priv = DriftWatch{})
// clang-format on

// Mobile particle i drifts by Δt v, or, in a rotating part, by Δt times its lab velocity in
// the frame of the step's start, carried into the frame of its end (EngineState::frame).
inline void drift(EngineState& s, int i, DriftWatch& w) {
  Particles& p = s.particles;
  if (s.frame.turning) {
    const FrameStep& f = s.frame;
    const Vec3 w_lab = p.v[i] + f.omega_from.cross(p.x[i] - f.centre);
    const Vec3 r = f.turn * (p.x[i] - f.centre + s.config.time_step * w_lab);
    p.x[i] = f.centre + r;
    p.v[i] = f.turn * w_lab - f.omega_to.cross(r);
    p.omega[i] = f.turn * (p.omega[i] + f.omega_from) - f.omega_to;
  } else {
    p.x[i] += s.config.time_step * p.v[i];
  }
  // A non-finite ω shows in the force, and so in v, at the next step.
  w.probe += (p.x[i].sum() + p.v[i].sum()) * 0.0;
  w.displaced((p.x[i] - s.x_at_build[i]).squaredNorm());
  w.max_v2 = std::max(w.max_v2, p.v[i].squaredNorm());
  if (s.removal && !s.removed[i] && !s.removal->contains(p.x[i])) {
    s.removed[i] = 1;
    ++w.newly_removed;
  }
}

}  // namespace tpms::dem
