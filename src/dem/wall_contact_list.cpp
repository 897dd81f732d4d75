#include "dem/wall_contact_list.hpp"

#include <omp.h>

#include <algorithm>
#include <string>

#include "common/error.hpp"
#include "dem/engine_state.hpp"

namespace tpms::dem {

void WallContactList::build(const Particles& p, WallSamplers& samplers, double skin,
                            const std::vector<int>& old_to_new, int threads, long long step) {
  const int n_mobile = static_cast<int>(p.mobile_count());
  const int n_walls = samplers.empty() ? 0 : static_cast<int>(samplers[0].size());

  // Previous histories keyed by the current particle index (entries stay sorted by wall).
  std::vector<int> old_start(n_mobile + 1, 0), old_wall;
  std::vector<Vec3> old_shear;
  if (!old_to_new.empty()) {
    std::vector<int> owner(size(), -1);
    for (std::size_t k = 0; k < size(); ++k) {
      const int a = old_to_new[particle[k]];
      if (a >= 0 && a < n_mobile && !shear[k].isZero(0.0)) {
        owner[k] = a;
        ++old_start[a + 1];
      }
    }
    for (int i = 0; i < n_mobile; ++i) old_start[i + 1] += old_start[i];
    old_wall.resize(old_start[n_mobile]);
    old_shear.resize(old_start[n_mobile]);
    std::vector<int> fill(old_start.begin(), old_start.end() - 1);
    for (std::size_t k = 0; k < size(); ++k) {
      if (owner[k] < 0) continue;
      old_wall[fill[owner[k]]] = wall[k];
      old_shear[fill[owner[k]]++] = shear[k];
    }
  }

  std::vector<std::uint8_t> near(static_cast<std::size_t>(n_mobile) * n_walls, 0);
  std::vector<int> row_count(n_mobile, 0);
  int deep_particle = n_mobile;
#pragma omp parallel num_threads(threads) if (n_mobile >= kParallelMin) \
    reduction(min : deep_particle)
  {
    auto& mine = samplers[omp_get_thread_num()];
#pragma omp for schedule(static)
    for (int i = 0; i < n_mobile; ++i) {
      for (int w = 0; w < n_walls; ++w) {
        const WallSample s = mine[w]->sample(p.x[i]);
        if (!s.resolved && s.distance < 0.0) deep_particle = std::min(deep_particle, i);
        if (s.resolved && s.distance - p.radius[i] < skin) {
          near[static_cast<std::size_t>(i) * n_walls + w] = 1;
          ++row_count[i];
        }
      }
    }
  }
  if (deep_particle < n_mobile)
    throw Error("step " + std::to_string(step) + ": particle id " +
                std::to_string(p.id[deep_particle]) +
                " has its centre inside a wall, deeper than the wall's band resolves");

  std::vector<int> row_begin(n_mobile + 1, 0);
  for (int i = 0; i < n_mobile; ++i) row_begin[i + 1] = row_begin[i] + row_count[i];
  const std::size_t n = row_begin[n_mobile];
  particle.resize(n);
  wall.resize(n);
  shear.assign(n, Vec3::Zero());
  force.assign(n, Vec3::Zero());
  overlap.assign(n, 0.0);
  normal.assign(n, Vec3::Zero());
  for (int i = 0; i < n_mobile; ++i) {
    int k = row_begin[i];
    for (int w = 0; w < n_walls; ++w) {
      if (!near[static_cast<std::size_t>(i) * n_walls + w]) continue;
      particle[k] = i;
      wall[k] = w;
      if (!old_to_new.empty())
        for (int o = old_start[i]; o < old_start[i + 1]; ++o)
          if (old_wall[o] == w) shear[k] = old_shear[o];
      ++k;
    }
  }
  index(n_mobile);
}

void WallContactList::index(int n_mobile) {
  torque.assign(particle.size(), Vec3::Zero());
  row_start.assign(n_mobile + 1, 0);
  for (int i : particle) ++row_start[i + 1];
  for (int i = 0; i < n_mobile; ++i) row_start[i + 1] += row_start[i];
}

}  // namespace tpms::dem
