#pragma once
// The wall counterpart of the Verlet list: the (mobile particle, wall) pairs that may touch
// before the next rebuild, sorted by particle then wall, with one tangential history each
// (PHYSICS.md §2 sphere–wall) carried across rebuilds.
#include <memory>
#include <vector>

#include "common/vec3.hpp"
#include "dem/particles.hpp"
#include "dem/wall_field.hpp"

namespace tpms::dem {

// samplers[t][w]: thread t's sampler of wall w.
using WallSamplers = std::vector<std::vector<std::unique_ptr<WallSampler>>>;

class WallContactList {
 public:
  // Lists a pair when φ − R < skin at build time: the walls are static in the part's frame
  // and no particle moves a full skin before the next rebuild. Throws Error naming the particle if its centre lies deeper in a wall
  // than the wall resolves. step: for that message.
  void build(const Particles& p, WallSamplers& samplers, double skin, const std::vector<int>& old_to_new, int threads,
             long long step);

  std::size_t size() const { return particle.size(); }
  // Recomputes row_start from particle and sizes torque (after build or a restore).
  void index(int n_mobile);
  std::vector<int> particle, wall, row_start;  // row_start: per mobile particle
  std::vector<Vec3> shear;                     // ξ of this particle against this wall
  std::vector<Vec3> force;                     // on the particle, last evaluation
  std::vector<Vec3> torque;                    // on the particle, last evaluation
  std::vector<double> overlap;                 // R − φ at the last evaluation (≤ 0: open)
  std::vector<Vec3> normal;                    // wall normal at the last touching evaluation
};

}  // namespace tpms::dem
