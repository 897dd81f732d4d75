#pragma once
// Voxels stored brick by brick (docs/DRAIN_MAP.md, "Speed and memory"): bricks of 4 × 4 × 4
// voxels (64, one cache line of bytes), the bricks x fastest, then y, then z, and inside a
// brick likewise. A flood whose front is a tilted plane touches one line per 16 voxels of the
// front in this order (a plane cuts a brick in about 4 × 4 voxels), where the row order
// (voxel_grid.hpp) touches one per voxel. The grid is padded to whole bricks; the padding is
// the caller's to fill (the drain map's floods hold solid there).
#include <array>
#include <cstddef>
#include <cstdint>

namespace tpms::voxel {

class BrickOrder {
 public:
  explicit BrickOrder(const std::array<int, 3>& n) : n_(n) {
    for (int a = 0; a < 3; ++a) bricks_[a] = static_cast<std::size_t>((n[a] + 3) / 4);
  }
  const std::array<int, 3>& n() const { return n_; }
  // Voxels stored, the padding included.
  std::size_t count() const { return bricks_[0] * bricks_[1] * bricks_[2] * 64; }
  // The index is a sum of one term per axis: index(i, j, k) = along(0, i) + along(1, j) + along(2, k).
  std::size_t along(int axis, int c) const {
    const std::size_t brick_stride = axis == 0 ? 64 : axis == 1 ? 64 * bricks_[0] : 64 * bricks_[0] * bricks_[1];
    return static_cast<std::size_t>(c >> 2) * brick_stride + static_cast<std::size_t>((c & 3) << (2 * axis));
  }
  std::size_t index(int i, int j, int k) const { return along(0, i) + along(1, j) + along(2, k); }
  std::array<int, 3> cell(std::size_t b) const {
    const std::size_t brick = b >> 6;
    const int w = static_cast<int>(b & 63);
    const std::size_t row = brick / bricks_[0];
    return {static_cast<int>(brick - row * bricks_[0]) << 2 | (w & 3),
            static_cast<int>(row % bricks_[1]) << 2 | (w >> 2 & 3), static_cast<int>(row / bricks_[1]) << 2 | w >> 4};
  }

 private:
  std::array<int, 3> n_;
  std::array<std::size_t, 3> bricks_{};
};

}  // namespace tpms::voxel
