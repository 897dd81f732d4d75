#include "voxel/widest_path.hpp"

#include <algorithm>
#include <limits>

namespace tpms::voxel {

std::vector<std::uint16_t> widest_exit(const VoxelGrid& grid, const std::vector<std::uint16_t>& level) {
  constexpr int kLevels = std::numeric_limits<std::uint16_t>::max() + 1;
  std::vector<std::uint16_t> best(grid.count(), 0);
  std::vector<std::vector<std::uint32_t>> bucket(kLevels);
  for (std::size_t v = 0; v < grid.count(); ++v)
    if (level[v] > 0 && grid.on_face(v)) {
      best[v] = level[v];
      bucket[level[v]].push_back(static_cast<std::uint32_t>(v));
    }
  for (int b = kLevels - 1; b > 0; --b) {
    std::vector<std::uint32_t>& q = bucket[b];
    while (!q.empty()) {
      const std::uint32_t v = q.back();
      q.pop_back();
      if (best[v] != b) continue;  // reached again, wider
      grid.for_faces(v, [&](std::size_t u) {
        const std::uint16_t through = std::min<std::uint16_t>(static_cast<std::uint16_t>(b), level[u]);
        if (through > best[u]) {
          best[u] = through;
          bucket[through].push_back(static_cast<std::uint32_t>(u));
        }
      });
    }
    std::vector<std::uint32_t>().swap(q);
  }
  return best;
}

std::int32_t PocketCores::of(std::size_t start) {
  path_.clear();
  std::size_t v = start;
  std::int32_t found;
  for (;;) {
    if (core_[v] >= 0) {
      found = core_[v];
      break;
    }
    path_.push_back(v);
    std::size_t up = v;
    std::uint16_t top = level_[v];
    grid_.for_block(v, [&](std::size_t u, int, int, int) {
      if (level_[u] > top) top = level_[u], up = u;
    });
    if (up == v) {
      found = static_cast<std::int32_t>(v);
      break;
    }
    v = up;
  }
  for (const std::size_t p : path_) core_[p] = found;
  return found;
}

}  // namespace tpms::voxel
