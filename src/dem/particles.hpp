#pragma once
// Particles as a struct of arrays (docs/DESIGN.md "The engine"): mobile particles first, frozen ones
// after them, so every loop over moving particles is contiguous. Ids are stable: storage is
// re-ordered and compacted, ids follow their particle.
#include <cstdint>
#include <vector>

#include "common/vec3.hpp"

namespace tpms::dem {

// One particle as a caller describes it. Frozen particles are wall particles (PHYSICS.md §3): never
// integrated, zero velocity; their given velocities are ignored.
struct ParticleInit {
  std::int64_t id;
  Vec3 x;
  double radius;
  bool frozen = false;
  Vec3 v = Vec3::Zero();
  Vec3 omega = Vec3::Zero();
  // An infinite moment of inertia: the particle slides but never turns, a "block" (the
  // inclined-plane friction test).
  bool rotation_locked = false;
};

class Particles {
 public:
  Particles() = default;
  // Orders mobile before frozen (keeping the given order within each); throws Error for a
  // repeated id, a radius ≤ 0 or a non-finite coordinate.
  Particles(const std::vector<ParticleInit>& init, double density);

  std::size_t size() const { return id.size(); }
  std::size_t mobile_count() const { return n_mobile; }
  bool is_frozen(std::size_t i) const { return i >= n_mobile; }

  // Keeps, in order, the particles i with keep[i]; returns old index → new index (−1: gone).
  // side_split becomes 0 when a side has no particle left.
  std::vector<int> compact(const std::vector<std::uint8_t>& keep);
  // New storage order: order[k] is the old index of the particle stored at k. It must keep
  // mobile particles before frozen ones.
  void permute(const std::vector<int>& order);

  std::vector<Vec3> x, v, omega, force, torque;
  std::vector<double> radius, mass, inv_mass, inv_inertia;  // inverses are 0 for frozen ones
  std::vector<std::int64_t> id;
  std::size_t n_mobile = 0;
  // The storage's two sides (spatial_order.hpp): mobile particles [0, side_split) and
  // [side_split, n_mobile), which the force kernel's blocks never straddle; 0: one side.
  // Set with the order, kept through compaction.
  std::size_t side_split = 0;
};

}  // namespace tpms::dem
