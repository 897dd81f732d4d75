#pragma once
// The DEM engine's public face: a Simulation is built once from particles, a
// material and walls, then stepped. Between calls its state is at a full step (positions and
// velocities at the same time). Everything a run needs to continue is in its checkpoint, and
// a restored run continues bit for bit.
//
//   Simulation sim(particles, config, {wall});
//   sim.run(250000, 5000, [](const Simulation& s) { /* retention, histograms, ... */ });
//
// Threads: OpenMP, results bit-identical for any thread count and from run to run.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/vec3.hpp"
#include "dem/cell_grid.hpp"
#include "dem/drift.hpp"
#include "dem/engine_state.hpp"
#include "dem/material.hpp"
#include "dem/particles.hpp"
#include "dem/removal_box.hpp"
#include "dem/simulation_config.hpp"
#include "dem/wall_field.hpp"

namespace tpms::dem {

class ForceKernel;
enum class Kick;

// One touching contact at the current state (PHYSICS.md §6 histograms).
struct Contact {
  std::int64_t id_i;    // the mobile particle
  std::int64_t id_j;    // the partner particle, or −1 − w for wall w
  bool partner_frozen;  // a frozen particle (false for walls)
  double overlap;       // δ (m)
  Vec3 normal;          // unit, from the partner to i
  Vec3 force;           // total contact force on i (N): Hertz, damping, cohesion, friction
  double normal_force;  // force·normal (N), repulsive positive
};

// The particles still present, in storage order.
struct Snapshot {
  std::vector<std::int64_t> id;
  std::vector<Vec3> x, v, omega;
  std::vector<double> radius;
  std::vector<std::uint8_t> frozen;
};

// Where step() spent its wall time since the Simulation was built or restored (not part of
// the checkpoint: a measurement, not state).
struct StepTimes {
  double integration = 0.0;  // s: the drift (and a call's first opening kick), removal and the rebuild trigger
  double rebuilds = 0.0;     // s: neighbour-list and wall-contact rebuilds (with re-sorting)
  double forces = 0.0;       // s: the force kernel (pairs, walls, gravity, the kicks)
};

class Simulation {
 public:
  // Throws Error for an invalid material, a time step beyond the Rayleigh guard, an initial
  // overlap beyond the guard, or a wall whose band is narrower than R + skin.
  Simulation(const std::vector<ParticleInit>& particles, const SimulationConfig& config,
             std::vector<std::shared_ptr<const WallField>> walls = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // Velocity Verlet (LIGGGHTS nve/sphere) for n steps. Throws Error naming the particle and
  // step on a non-finite state, an overlap beyond the guard, or a speed beyond what the
  // scene's energy allows (runaway_guard.hpp).
  void step(std::int64_t n = 1);
  // n steps, calling observe after every `every` steps (and after the last).
  void run(std::int64_t n, std::int64_t every, const std::function<void(const Simulation&)>& observe);

  // Gravity may change between steps (a tilt, gravity switched on after packing); the
  // checkpoint records the current value.
  void set_gravity(const Vec3& g);
  // Every particle's velocity and spin set to zero, its contacts' histories kept: a kinetic
  // energy quench, the device that settles a bed (packing/law_relax.hpp), not a physical force.
  void quench();

  std::int64_t step_count() const { return step_; }
  double time() const { return static_cast<double>(step_) * state_.config.time_step; }
  const SimulationConfig& config() const { return state_.config; }
  int threads() const { return state_.threads; }  // the thread count in use
  std::string kernel_name() const;
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Raw storage. Mobile particles that left the removal box stay in it, flagged, until the
  // next neighbour rebuild compacts them away (LIGGGHTS drops lost atoms the same way).
  const Particles& particles() const { return state_.particles; }
  bool is_removed(std::size_t i) const { return i < state_.removed.size() && state_.removed[i]; }
  Snapshot snapshot() const;  // positions in the periodic box along a periodic axis (wrapped)
  std::int64_t removed_count() const { return removed_total_; }  // ever removed by the box
  std::int64_t present_mobile_count() const;                     // mobile, not removed
  double kinetic_energy() const;  // translation + rotation of present mobile particles (J)

  std::vector<Contact> contacts() const;
  // ξ of the listed pair of these two particles (either order, sign as from a to b); nullopt
  // if the pair is not in the neighbour list.
  std::optional<Vec3> pair_history(std::int64_t id_a, std::int64_t id_b) const;
  // The neighbour list as it stands (diagnostics and tests).
  const PairList& pairs() const { return state_.pairs; }
  std::size_t pair_count() const { return state_.pairs.size(); }
  std::int64_t neighbor_rebuilds() const { return rebuilds_; }
  const StepTimes& step_times() const { return times_; }

  // Binary, complete (particles, histories, neighbour lists, forces, counters); written to a
  // temporary name and renamed. Walls are not stored: restore() takes them again and checks
  // their descriptions. threads may differ from the saved run's.
  void save_checkpoint(const std::filesystem::path& path) const;
  static Simulation restore(const std::filesystem::path& path, std::vector<std::shared_ptr<const WallField>> walls,
                            int threads = 0);

 private:
  Simulation() = default;
  // Every checkpointed field, in file order, for Io = the writer (Self const) or the reader.
  template <class Io, class Self>
  static void checkpoint_fields(Io& io, Self& sim);
  void start(bool fresh);
  // Sets EngineState::frame for the drift from step from_step to the next (rotation.hpp).
  void turn_frame(std::int64_t from_step);
  void rebuild();
  // The drift the kernel made (Kick::CloseOpenDrift).
  DriftWatch compute_forces(bool update_history, bool record, Kick kick);
  // Gravity in the cell's frame at the end of step at (rotation.hpp), without the shaking.
  Vec3 gravity_at(std::int64_t at) const;
  [[noreturn]] void runaway(double max_v2) const;

  EngineState state_;
  std::unique_ptr<ForceKernel> kernel_;
  CellGrid grid_;
  std::int64_t step_ = 0;
  std::int64_t removed_total_ = 0;
  std::int64_t removed_pending_ = 0;  // flagged, not compacted yet
  std::int64_t rebuilds_ = 0;
  double runaway_speed_ = 0.0;  // runaway_guard.hpp, set when the run (re)starts
  StepTimes times_;
  std::vector<std::string> warnings_;
};

}  // namespace tpms::dem
