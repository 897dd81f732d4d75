#pragma once
// A regular grid of cubic voxels over a box (x fastest, then y, then z), and the neighbourhoods
// the voxel analyses walk: openings (docs/OPENINGS.md) and the drain map (docs/DRAIN_MAP.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "common/vec3.hpp"
#include "surface/box.hpp"

namespace tpms::voxel {

class VoxelGrid {
 public:
  // From the box's low corner, enough voxels to cover it (at least one per axis); `what` names
  // the grid in the error for 2^31 voxels or more.
  VoxelGrid(const surface::Box& box, double voxel, const std::string& what)
      : VoxelGrid(box, voxel, what, [&](double edge) { return std::max(1.0, std::ceil(edge / voxel - 1e-9)); }) {}
  // The whole number of voxels nearest to each edge (at least one), centred on the box: every
  // voxel centre lies inside the box, and the grid's faces within a quarter voxel of its faces.
  static VoxelGrid centred(const surface::Box& box, double voxel, const std::string& what) {
    VoxelGrid g(box, voxel, what, [&](double edge) { return std::max(1.0, std::round(edge / voxel)); });
    g.lo_ = 0.5 * (box.lo + box.hi) - 0.5 * voxel * Vec3(g.n_[0], g.n_[1], g.n_[2]);
    return g;
  }
  template <class Count>
  VoxelGrid(const surface::Box& box, double voxel, const std::string& what, Count count) : lo_(box.lo), h_(voxel) {
    double total = 1.0;
    std::array<double, 3> along{};
    for (int a = 0; a < 3; ++a) total *= along[a] = count(box.size()[a]);
    if (!(total < std::numeric_limits<std::int32_t>::max()))
      throw Error("the " + what + " grid would have " + exact(total) +
                  " voxels (allowed: fewer than 2^31): take a larger voxel");
    for (int a = 0; a < 3; ++a) n_[a] = static_cast<int>(along[a]);
    count_ = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  }
  const std::array<int, 3>& n() const { return n_; }
  std::size_t count() const { return count_; }
  double voxel() const { return h_; }
  const Vec3& lo() const { return lo_; }
  std::array<std::int64_t, 3> stride() const { return {1, n_[0], static_cast<std::int64_t>(n_[0]) * n_[1]}; }
  std::size_t index(int i, int j, int k) const {
    return i + static_cast<std::size_t>(n_[0]) * (j + static_cast<std::size_t>(n_[1]) * k);
  }
  std::size_t index_of(const Vec3& x) const {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = static_cast<int>(std::clamp(std::floor((x[a] - lo_[a]) / h_), 0.0, static_cast<double>(n_[a] - 1)));
    return index(c[0], c[1], c[2]);
  }
  std::array<int, 3> cell(std::size_t v) const {
    return {static_cast<int>(v % n_[0]), static_cast<int>((v / n_[0]) % n_[1]),
            static_cast<int>(v / (static_cast<std::size_t>(n_[0]) * n_[1]))};
  }
  Vec3 centre(std::size_t v) const {
    const std::array<int, 3> c = cell(v);
    return lo_ + h_ * Vec3(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5);
  }
  bool on_face(std::size_t v) const {
    const std::array<int, 3> c = cell(v);
    for (int a = 0; a < 3; ++a)
      if (c[a] == 0 || c[a] == n_[a] - 1) return true;
    return false;
  }
  // f(u) for every voxel u of the 3 x 3 x 3 block around v that lies in the grid, v included,
  // in a fixed order (z, then y, then x, from low to high).
  template <class F>
  void for_block(std::size_t v, F&& f) const {
    const std::array<int, 3> c = cell(v);
    for (int dk = std::max(-1, -c[2]); dk <= std::min(1, n_[2] - 1 - c[2]); ++dk)
      for (int dj = std::max(-1, -c[1]); dj <= std::min(1, n_[1] - 1 - c[1]); ++dj)
        for (int di = std::max(-1, -c[0]); di <= std::min(1, n_[0] - 1 - c[0]); ++di)
          f(index(c[0] + di, c[1] + dj, c[2] + dk), di, dj, dk);
  }
  // f(i, j, k) for every voxel on the grid's faces, once each, z then y then x from low to high.
  template <class F>
  void for_each_on_faces(F&& f) const {
    for (int k = 0; k < n_[2]; ++k)
      for (int j = 0; j < n_[1]; ++j) {
        const bool whole_row = k == 0 || k == n_[2] - 1 || j == 0 || j == n_[1] - 1;
        for (int i = 0; i < n_[0]; i += whole_row || i == n_[0] - 1 ? 1 : n_[0] - 1) f(i, j, k);
      }
  }
  // f(u) for the (up to) six voxels that share a face with v.
  template <class F>
  void for_faces(std::size_t v, F&& f) const {
    const std::array<int, 3> c = cell(v);
    const std::array<std::int64_t, 3> s = stride();
    for (int a = 0; a < 3; ++a)
      for (const int step : {-1, 1}) {
        const int ca = c[a] + step;
        if (ca >= 0 && ca < n_[a]) f(static_cast<std::size_t>(static_cast<std::int64_t>(v) + step * s[a]));
      }
  }

 private:
  Vec3 lo_;
  double h_;
  std::array<int, 3> n_{};
  std::size_t count_ = 0;
};

}  // namespace tpms::voxel
