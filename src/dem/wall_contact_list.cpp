#include "dem/wall_contact_list.hpp"

#include <omp.h>

#include <algorithm>
#include <string>

#include "common/buckets.hpp"
#include "common/error.hpp"
#include "dem/engine_state.hpp"

namespace tpms::dem {

void WallContactList::build(const Particles& p, WallSamplers& samplers, double skin, const std::vector<int>& old_to_new,
                            int threads, long long step) {
  const int n_mobile = static_cast<int>(p.mobile_count());
  const int n_walls = samplers.empty() ? 0 : static_cast<int>(samplers[0].size());

  // Previous histories keyed by the current particle index (entries stay sorted by wall).
  std::vector<int> old_start(n_mobile + 1, 0), old_wall;
  std::vector<Vec3> old_shear;
  if (!old_to_new.empty()) {
    Buckets owned = bucket_by(n_mobile, size(), [&](std::size_t k) {
      const int a = old_to_new[particle[k]];
      return a >= 0 && a < n_mobile && !shear[k].isZero(0.0) ? a : -1;
    });
    old_start = std::move(owned.start);
    for (const int k : owned.items) {
      old_wall.push_back(wall[k]);
      old_shear.push_back(shear[k]);
    }
  }

  std::vector<std::uint8_t> near(static_cast<std::size_t>(n_mobile) * n_walls, 0);
  std::vector<int> row_count(n_mobile, 0);
  int deep_particle = n_mobile;
// clang-format off
#pragma omp parallel num_threads(threads) if (n_mobile >= kParallelMin) \
    reduction(min : deep_particle)
  // clang-format on
  {
    auto& mine = samplers[omp_get_thread_num()];
// clang-format off
#pragma omp for schedule(static)
    // clang-format on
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
    throw Error("step " + std::to_string(step) + ": particle id " + std::to_string(p.id[deep_particle]) +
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
  row_start = row_starts(n_mobile, particle.size(), [&](std::size_t k) { return particle[k]; });
}

}  // namespace tpms::dem
