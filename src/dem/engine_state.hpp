#pragma once
// Everything the force kernels read and write, in one place so the compiled kernels stay
// small and the simulation owns the time loop.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "common/vec3.hpp"
#include "dem/contact_constants.hpp"
#include "dem/frozen_pair_list.hpp"
#include "dem/pair_list.hpp"
#include "dem/particles.hpp"
#include "dem/periodic.hpp"
#include "dem/simulation_config.hpp"
#include "dem/wall_contact_list.hpp"
#include "dem/wall_field.hpp"

namespace tpms::dem {

// Below this many mobile particles a loop runs on one thread: forking costs more than it saves.
inline constexpr int kParallelMin = 512;

// The part's rotation over the step whose drift is under way, [t₀, t₁] (rotation.hpp): the
// drift x += Δt (v + Ω₀ × r) is taken in the frame at t₀ with the lab velocity, then carried
// into the frame at t₁ by turn, and the velocity and spin made relative to the part again
// with Ω₁. Off when the part does not turn over the step (no rotation, or a held tilt): the
// drift is x += Δt v.
struct FrameStep {
  bool turning = false;
  Vec3 centre = Vec3::Zero();
  Vec3 omega_from = Vec3::Zero(), omega_to = Vec3::Zero();  // Ω(t₀), Ω(t₁)
  Mat3 turn = Mat3::Identity();                             // frame_turn(t₀, t₁)
};

struct EngineState {
  SimulationConfig config;  // as built (set_gravity may change its gravity)
  ContactConstants law;     // derived from config.material
  // What every mobile particle's mass is accelerated by besides its contacts at the force
  // evaluation under way: gravity (turned into the part's frame when it rotates), less the
  // part's acceleration when it vibrates (vibration.hpp).
  Vec3 body_acceleration = Vec3::Zero();
  FrameStep frame;  // the change of frame of the drift under way, when the part rotates
  int threads = 1;  // the thread count in use (config.threads, or OpenMP's default)
  MinimumImage image;  // of config.periodic: a pair's relative position (periodic.hpp)
  // config.removal_box open along the periodic axes: what the drift removes by
  std::optional<RemovalBox> removal;
  Particles particles;
  PairList pairs;
  FrozenPairList frozen_pairs;  // empty unless KernelSwitches::frozen_pairs
  std::vector<std::shared_ptr<const WallField>> walls;
  WallContactList wall_contacts;
  WallSamplers samplers;  // [thread][wall]
  // What the drift (drift.hpp) reads and writes besides the particles.
  std::vector<Vec3> x_at_build;       // mobile positions at the last neighbour rebuild
  std::vector<std::uint8_t> removed;  // per mobile particle: left the box, not compacted yet
};

// Where the last force evaluation found an overlap beyond max_overlap_fraction of the
// smaller radius: the lowest such pair and wall-contact index, or −1.
struct OverlapBreach {
  long long pair = -1;
  long long wall_contact = -1;
};

}  // namespace tpms::dem
