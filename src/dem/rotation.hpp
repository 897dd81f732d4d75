#pragma once
// The rotation of the part (PHYSICS.md §7): a two-axis de-powdering programme. The part spins
// at a constant rate ω_s about an axis â fixed in the part, and the station tilts it by an
// angle θ(t) about an axis b̂ fixed in the station (the part's frame at t = 0), both through
// the centre c. The part's orientation since t = 0 (lab ← part) is
//   P(t) = Rot(b̂, θ(t)) · Rot(â, ω_s t),
// and its angular velocity, in the part's frame,
//   Ω(t) = θ̇(t) Rot(â, ω_s t)ᵀ b̂ + ω_s â.
// θ(t) follows a list of keys (t_k, θ_k): 0 before the first key unless it is at t = 0,
// θ_k held after the last, and between two keys the smooth ramp
//   θ = θ_a + (θ_b − θ_a)(3s² − 2s³),  s = (t − t_a)/(t_b − t_a),
// whose rate is zero at both keys (a hold is two keys of the same angle). The engine solves in
// the part's frame, where the walls and the removal box stand still: gravity turns as P(t)ᵀ g,
// and every step's drift is taken in the frame the part has at the step's start and carried
// into the frame it has at the step's end (Simulation, drift.hpp), which gives the Coriolis,
// centrifugal and Euler forces exactly: a free sphere follows its lab path to round-off.
#include <vector>

#include "common/vec3.hpp"

namespace tpms::dem {

struct TiltKey {
  double time = 0.0;   // t_k (s)
  double angle = 0.0;  // θ_k (rad)
};

struct Rotation {
  Vec3 centre = Vec3::Zero();      // c (m), in the part's frame: a point of both axes
  Vec3 spin_axis = Vec3::UnitZ();  // â, unit, fixed in the part
  double spin_rate = 0.0;          // ω_s (rad/s); 0: no spin
  Vec3 tilt_axis = Vec3::UnitX();  // b̂, unit, fixed in the station
  std::vector<TiltKey> tilt;       // times strictly increasing; empty: no tilt

  bool active() const { return spin_rate != 0.0 || !tilt.empty(); }
  double angle(double t) const;           // θ(t) (rad)
  double angle_rate(double t) const;      // θ̇(t) (rad/s)
  Mat3 orientation(double t) const;       // P(t)
  Vec3 angular_velocity(double t) const;  // Ω(t), in the part's frame (rad/s)
  // A bound on |Ω| over the whole programme: |ω_s| plus the fastest ramp's peak θ̇, 1.5 Δθ/Δt.
  double max_rate() const;
  // A bound on |Ω̇|: the fastest ramp's peak θ̈, 6 Δθ/Δt², plus |ω_s| times its peak θ̇.
  double max_angular_acceleration() const;
  // Until when the part moves: infinity while it spins, else the last key's time (0 if none).
  double moves_until() const;
  // The shortest ramp between two keys of different angles (s); infinity if none.
  double shortest_ramp() const;
};

// The step's change of frame: a point at rest in the lab at r (from c) in the part's frame at
// t₀ is at turn(t₀, t₁)·r in the part's frame at t₁; turn = P(t₁)ᵀ P(t₀).
Mat3 frame_turn(const Rotation& rotation, double t0, double t1);

// Throws Error naming the bad value and what is allowed: a non-unit or non-finite axis or
// centre, a non-finite rate, key times negative or not increasing, a non-finite angle.
void validate(const Rotation& rotation);

}  // namespace tpms::dem
