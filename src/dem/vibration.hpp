#pragma once
// The vibration of the part (PHYSICS.md §7): a prescribed translation of the rigid part along
// a unit direction ê, started at rest,
//   u(t) = A (1 − cos φ(t)) ê,  φ(t) = 2π (f₀ τ + ½ k τ²),  τ = t − t_start,
// k = (f₁ − f₀)/(t_stop − t_start) the rate of a linear frequency sweep (0 without one). The
// engine solves in the part's frame, where the walls and the removal box stand still and
// every particle feels the inertial acceleration −ü(t) on top of gravity:
//   ü(t) = A (φ̈ sin φ + φ̇² cos φ) ê,  φ̇ = 2π (f₀ + k τ),  φ̈ = 2π k.
// u̇ = A φ̇ sin φ is zero at the start, and the vibration ends at the first whole cycle
// (φ = 2πn) at or after t_stop, so the part is at rest at both ends: no velocity jump, no
// impulse on the powder. Outside [t_start, t_end] ü = 0.
#include "common/vec3.hpp"

namespace tpms::dem {

struct Vibration {
  Vec3 direction = Vec3::UnitZ();  // ê, unit, in the part's frame
  double amplitude = 0.0;          // A (m): half the peak-to-peak stroke
  double frequency = 0.0;          // f₀ (Hz), at t_start
  double sweep_to = 0.0;           // f₁ (Hz), at t_stop; equal to f₀: no sweep
  double start = 0.0;              // t_start (s)
  double stop = 0.0;               // t_stop (s), > t_start

  bool active() const { return amplitude > 0.0; }
  double sweep_rate() const { return (sweep_to - frequency) / (stop - start); }  // k (Hz/s)
  // t_end: the end of the cycle that t_stop falls in (t_stop itself when it ends one).
  double end() const;
  // u(t), the part's displacement (m), u̇(t), its velocity (m/s), and ü(t), its acceleration
  // (m/s²).
  Vec3 displacement(double t) const;
  Vec3 velocity(double t) const;
  Vec3 acceleration(double t) const;
  // The highest frequency (Hz): max(f₀, f at the end), and bounds over the whole vibration:
  // the largest |ü| and |u̇|.
  double max_frequency() const;
  double peak_acceleration() const;
  double peak_speed() const;
};

// Throws Error naming the bad value and what is allowed: a non-unit or non-finite direction,
// A ≤ 0, f₀ or f₁ ≤ 0, t_stop ≤ t_start or t_start < 0.
void validate(const Vibration& v);

}  // namespace tpms::dem
