#include "packing/openings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "common/distance_transform.hpp"
#include "common/error.hpp"
#include "common/number_text.hpp"
#include "surface/shell_spec.hpp"

namespace tpms::packing {
namespace {

// g is kept in steps of voxel / kStepsPerVoxel, in 16 bits (up to 4 096 voxels of clearance;
// kMaxLevel also stands for "no wall at all").
constexpr int kStepsPerVoxel = 16;
constexpr int kMaxLevel = 65535;

class Grid {
 public:
  Grid(const surface::Box& box, double voxel) : lo_(box.lo), h_(voxel) {
    double total = 1.0;
    std::array<double, 3> along{};
    for (int a = 0; a < 3; ++a) total *= along[a] = std::max(1.0, std::ceil(box.size()[a] / voxel - 1e-9));
    if (!(total < std::numeric_limits<std::int32_t>::max()))
      throw Error("the openings grid would have " + exact(total) +
                  " voxels (allowed: fewer than 2^31): take a larger voxel");
    for (int a = 0; a < 3; ++a) n_[a] = static_cast<int>(along[a]);
    count_ = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  }
  const std::array<int, 3>& n() const { return n_; }
  std::size_t count() const { return count_; }
  std::size_t index(int i, int j, int k) const {
    return i + static_cast<std::size_t>(n_[0]) * (j + static_cast<std::size_t>(n_[1]) * k);
  }
  std::size_t index_of(const Vec3& x) const {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = static_cast<int>(std::clamp(std::floor((x[a] - lo_[a]) / h_), 0.0, static_cast<double>(n_[a] - 1)));
    return index(c[0], c[1], c[2]);
  }
  Vec3 centre(std::size_t v) const {
    const std::size_t i = v % n_[0], j = (v / n_[0]) % n_[1], k = v / (static_cast<std::size_t>(n_[0]) * n_[1]);
    return lo_ + h_ * Vec3(i + 0.5, j + 0.5, k + 0.5);
  }
  std::array<int, 3> cell(std::size_t v) const {
    return {static_cast<int>(v % n_[0]), static_cast<int>((v / n_[0]) % n_[1]),
            static_cast<int>(v / (static_cast<std::size_t>(n_[0]) * n_[1]))};
  }
  bool on_face(std::size_t v) const {
    const std::array<int, 3> c = cell(v);
    for (int a = 0; a < 3; ++a)
      if (c[a] == 0 || c[a] == n_[a] - 1) return true;
    return false;
  }

 private:
  Vec3 lo_;
  double h_;
  std::array<int, 3> n_{};
  std::size_t count_ = 0;
};

// g of every voxel in steps of voxel / kStepsPerVoxel (0 inside a wall sphere): the distance to
// the surface of the nearest of the wall spheres that are the nearest centres of the voxel and
// of its 26 neighbours (the nearest centre is not always the nearest surface where sizes
// differ, and a centre is placed in its voxel before the nearest one is found).
std::vector<std::uint16_t> clearance_levels(const Grid& g, const WallSpheres& wall, double voxel) {
  std::vector<int> seed(g.count(), -1);
  for (std::size_t w = 0; w < wall.x.size(); ++w) seed[g.index_of(wall.x[w])] = static_cast<int>(w);
  const std::vector<int> nearest = nearest_seed(g.n(), std::move(seed));
  std::vector<std::uint16_t> level(g.count());
  const double step = voxel / kStepsPerVoxel;
  const std::array<int, 3>& n = g.n();
#pragma omp parallel for schedule(static)
  for (std::int64_t v = 0; v < static_cast<std::int64_t>(g.count()); ++v) {
    const std::array<int, 3> c = g.cell(v);
    const Vec3 x = g.centre(v);
    double clearance = std::numeric_limits<double>::infinity();
    for (int dk = std::max(-1, -c[2]); dk <= std::min(1, n[2] - 1 - c[2]); ++dk)
      for (int dj = std::max(-1, -c[1]); dj <= std::min(1, n[1] - 1 - c[1]); ++dj)
        for (int di = std::max(-1, -c[0]); di <= std::min(1, n[0] - 1 - c[0]); ++di) {
          const int w = nearest[g.index(c[0] + di, c[1] + dj, c[2] + dk)];
          if (w >= 0) clearance = std::min(clearance, (x - wall.x[w]).norm() - wall.radius[w]);
        }
    level[v] = static_cast<std::uint16_t>(std::clamp(std::floor(clearance / step), 0.0, double(kMaxLevel)));
  }
  return level;
}

// b of every voxel: the widest path to a box face (the largest level it can keep all the way),
// by a flood from the faces that always takes the widest voxel reached so far (a bucket queue:
// the levels are small integers).
std::vector<std::uint16_t> widest_exit(const Grid& g, const std::vector<std::uint16_t>& level) {
  std::vector<std::uint16_t> best(g.count(), 0);
  std::vector<std::vector<std::uint32_t>> bucket(kMaxLevel + 1);
  for (std::size_t v = 0; v < g.count(); ++v)
    if (level[v] > 0 && g.on_face(v)) {
      best[v] = level[v];
      bucket[level[v]].push_back(static_cast<std::uint32_t>(v));
    }
  const std::array<int, 3>& n = g.n();
  const std::array<std::int64_t, 3> stride{1, n[0], static_cast<std::int64_t>(n[0]) * n[1]};
  for (int b = kMaxLevel; b > 0; --b) {
    std::vector<std::uint32_t>& q = bucket[b];
    while (!q.empty()) {
      const std::uint32_t v = q.back();
      q.pop_back();
      if (best[v] != b) continue;  // reached again, wider
      const std::array<int, 3> c = g.cell(v);
      for (int a = 0; a < 3; ++a)
        for (const int s : {-1, 1}) {
          const int ca = c[a] + s;
          if (ca < 0 || ca >= n[a]) continue;
          const std::uint32_t u = static_cast<std::uint32_t>(v + s * stride[a]);
          const std::uint16_t through = std::min<std::uint16_t>(static_cast<std::uint16_t>(b), level[u]);
          if (through > best[u]) {
            best[u] = through;
            bucket[through].push_back(u);
          }
        }
    }
    std::vector<std::uint32_t>().swap(q);
  }
  return best;
}

// The pocket core of voxel v: steepest ascent of the level over the 26 neighbours (the first
// of equal ones, in a fixed order) to a local maximum. Cores found are remembered along the way
// (core[v] = -1: not yet known).
std::int32_t pocket_core(const Grid& g, const std::vector<std::uint16_t>& level, std::vector<std::int32_t>& core,
                         std::size_t start) {
  const std::array<int, 3>& n = g.n();
  std::vector<std::size_t> path;
  std::size_t v = start;
  std::int32_t found;
  for (;;) {
    if (core[v] >= 0) {
      found = core[v];
      break;
    }
    path.push_back(v);
    const std::array<int, 3> c = g.cell(v);
    std::size_t up = v;
    std::uint16_t top = level[v];
    for (int dk = std::max(-1, -c[2]); dk <= std::min(1, n[2] - 1 - c[2]); ++dk)
      for (int dj = std::max(-1, -c[1]); dj <= std::min(1, n[1] - 1 - c[1]); ++dj)
        for (int di = std::max(-1, -c[0]); di <= std::min(1, n[0] - 1 - c[0]); ++di) {
          const std::size_t u = g.index(c[0] + di, c[1] + dj, c[2] + dk);
          if (level[u] > top) top = level[u], up = u;
        }
    if (up == v) {
      found = static_cast<std::int32_t>(v);
      break;
    }
    v = up;
  }
  for (const std::size_t p : path) core[p] = found;
  return found;
}

}  // namespace

std::vector<double> exit_widths(const surface::Box& box, const WallSpheres& wall, const std::vector<Vec3>& trapped,
                                double voxel, OpeningsGrid* grid,
                                const std::function<void(const std::string&)>& progress) {
  if (!(voxel > 0.0)) throw Error("the openings voxel " + exact(voxel) + " m is not allowed (allowed: > 0)");
  const Grid g(box, voxel);
  if (grid) *grid = OpeningsGrid{g.n(), voxel};
  if (progress) progress("distances to the wall");
  const std::vector<std::uint16_t> level = clearance_levels(g, wall, voxel);
  if (progress) progress("widest ways out");
  const std::vector<std::uint16_t> best = widest_exit(g, level);
  if (progress) progress("pockets");
  std::vector<std::int32_t> core(g.count(), -1);
  std::vector<double> width;
  width.reserve(trapped.size());
  const double step = voxel / kStepsPerVoxel;
  for (const Vec3& x : trapped) {
    // Open: no gap on the way out narrower than the pocket's core itself (a pocket that opens
    // onto a face), or no wall within the levels' range.
    const std::int32_t c = pocket_core(g, level, core, g.index_of(x));
    const bool open = best[c] == level[c] || best[c] == kMaxLevel;
    width.push_back(open ? std::numeric_limits<double>::infinity() : 2.0 * step * best[c]);
  }
  return width;
}

std::vector<double> exit_widths(const Scene& scene, double voxel_over_d, OpeningsGrid* grid,
                                const std::function<void(const std::string&)>& progress) {
  WallSpheres wall;
  std::vector<Vec3> trapped;
  for (std::size_t i = 0; i < scene.x.size(); ++i) {
    if (scene.role[i] == Role::Wall) {
      wall.x.push_back(scene.x[i]);
      wall.radius.push_back(scene.radius[i]);
    } else {
      trapped.push_back(scene.x[i]);
    }
  }
  return exit_widths(surface::clip_box(scene.config.shell), wall, trapped, voxel_over_d * scene.config.diameter, grid,
                     progress);
}

}  // namespace tpms::packing
