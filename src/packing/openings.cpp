#include "packing/openings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "surface/shell_spec.hpp"

namespace tpms::packing {
namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();
// g is kept in steps of voxel / kStepsPerVoxel, in 16 bits (up to 4 096 voxels of clearance).
constexpr int kStepsPerVoxel = 16;
constexpr int kMaxLevel = 65535;

// One line of the exact squared distance transform (Felzenszwalb and Huttenlocher, "Distance
// transforms of sampled functions", 2012): d[q] = min_p (q - p)^2 + f[p], and the feature of
// the minimising p carried along. v, z: the lower envelope's parabolas and their boundaries.
void distance_line(const std::vector<float>& f, const std::vector<int>& feature_in, int n, std::vector<float>& d,
                   std::vector<int>& feature_out, std::vector<int>& v, std::vector<double>& z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kFar) continue;
    const double fq = static_cast<double>(f[q]) + static_cast<double>(q) * q;
    double s = -std::numeric_limits<double>::infinity();
    while (k >= 0) {
      const int p = v[k];
      s = (fq - (static_cast<double>(f[p]) + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    if (k < 0) s = -std::numeric_limits<double>::infinity();
    ++k;
    v[k] = q;
    z[k] = s;
  }
  if (k < 0) {
    std::fill_n(d.begin(), static_cast<std::size_t>(n), kFar);
    std::fill_n(feature_out.begin(), static_cast<std::size_t>(n), -1);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (j < k && z[j + 1] < q) ++j;
    const int p = v[j];
    d[q] = static_cast<float>(static_cast<double>(q - p) * (q - p) + f[p]);
    feature_out[q] = feature_in[p];
  }
}

class Grid {
 public:
  Grid(const surface::Box& box, double voxel) : lo_(box.lo), h_(voxel) {
    for (int a = 0; a < 3; ++a) n_[a] = std::max(1, static_cast<int>(std::ceil(box.size()[a] / voxel - 1e-9)));
    count_ = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  }
  const std::array<int, 3>& n() const { return n_; }
  std::size_t count() const { return count_; }
  std::size_t index(int i, int j, int k) const { return i + static_cast<std::size_t>(n_[0]) * (j + static_cast<std::size_t>(n_[1]) * k); }
  std::size_t index_of(const Vec3& x) const {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(static_cast<int>(std::floor((x[a] - lo_[a]) / h_)), 0, n_[a] - 1);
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

// The nearest wall sphere of every voxel (its index; -1 with no wall at all): the exact
// distance transform of the voxels holding wall centres, one axis after the other.
std::vector<int> nearest_wall(const Grid& g, const WallSpheres& wall) {
  std::vector<float> dist(g.count(), kFar);
  std::vector<int> feature(g.count(), -1);
  for (std::size_t w = 0; w < wall.x.size(); ++w) {
    const std::size_t v = g.index_of(wall.x[w]);
    dist[v] = 0.0f;
    feature[v] = static_cast<int>(w);
  }
  const std::array<int, 3>& n = g.n();
  const int longest = std::max({n[0], n[1], n[2]});
  std::vector<float> f(longest), d(longest);
  std::vector<int> fin(longest), fout(longest), v(longest);
  std::vector<double> z(longest + 1);
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (int u2 = 0; u2 < n[a2]; ++u2)
      for (int u1 = 0; u1 < n[a1]; ++u1) {
        std::array<int, 3> c{};
        c[a1] = u1;
        c[a2] = u2;
        for (int q = 0; q < n[axis]; ++q) {
          c[axis] = q;
          const std::size_t i = g.index(c[0], c[1], c[2]);
          f[q] = dist[i];
          fin[q] = feature[i];
        }
        distance_line(f, fin, n[axis], d, fout, v, z);
        for (int q = 0; q < n[axis]; ++q) {
          c[axis] = q;
          const std::size_t i = g.index(c[0], c[1], c[2]);
          dist[i] = d[q];
          feature[i] = fout[q];
        }
      }
  }
  return feature;
}

// g of every voxel in steps of voxel / kStepsPerVoxel: 0 inside a wall sphere.
std::vector<std::uint16_t> clearance_levels(const Grid& g, const WallSpheres& wall, double voxel) {
  const std::vector<int> nearest = nearest_wall(g, wall);
  std::vector<std::uint16_t> level(g.count());
  const double step = voxel / kStepsPerVoxel;
#pragma omp parallel for schedule(static)
  for (std::int64_t v = 0; v < static_cast<std::int64_t>(g.count()); ++v) {
    const int w = nearest[v];
    if (w < 0) {
      level[v] = kMaxLevel;
      continue;
    }
    const double clearance = (g.centre(v) - wall.x[w]).norm() - wall.radius[w];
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
// of equal ones, in a fixed order) to a local maximum, or to a box face (returned as -1).
// Cores found are remembered along the way (core[v] = -2: not yet known).
std::int32_t pocket_core(const Grid& g, const std::vector<std::uint16_t>& level, std::vector<std::int32_t>& core,
                         std::size_t start) {
  std::vector<std::size_t> path;
  std::size_t v = start;
  std::int32_t found;
  for (;;) {
    if (core[v] != -2) {
      found = core[v];
      break;
    }
    path.push_back(v);
    if (g.on_face(v)) {
      found = -1;
      break;
    }
    const std::array<int, 3> c = g.cell(v);
    std::size_t up = v;
    std::uint16_t top = level[v];
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const std::size_t u = g.index(c[0] + di, c[1] + dj, c[2] + dk);  // inside: v is not on a face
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
                                double voxel, OpeningsGrid* grid, const std::function<void(const std::string&)>& progress) {
  if (!(voxel > 0.0)) throw Error("the openings voxel must be positive");
  const Grid g(box, voxel);
  if (g.count() >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error("the openings grid of " + std::to_string(g.count()) + " voxels is too large: take a larger voxel");
  if (grid) *grid = OpeningsGrid{g.n(), voxel};
  if (progress) progress("distances to the wall");
  const std::vector<std::uint16_t> level = clearance_levels(g, wall, voxel);
  if (progress) progress("widest ways out");
  const std::vector<std::uint16_t> best = widest_exit(g, level);
  if (progress) progress("pockets");
  std::vector<std::int32_t> core(g.count(), -2);
  std::vector<double> width;
  width.reserve(trapped.size());
  const double step = voxel / kStepsPerVoxel;
  for (const Vec3& x : trapped) {
    const std::int32_t c = pocket_core(g, level, core, g.index_of(x));
    // A core with no wall within the levels' range is as open as one on a face.
    const bool open = c < 0 || best[c] == kMaxLevel;
    width.push_back(open ? std::numeric_limits<double>::infinity() : 2.0 * step * best[c]);
  }
  return width;
}

std::vector<double> exit_widths(const Scene& scene, double voxel_over_d, OpeningsGrid* grid,
                                const std::function<void(const std::string&)>& progress) {
  if (!(voxel_over_d > 0.0 && voxel_over_d <= 1.0))
    throw Error("--voxel " + exact(voxel_over_d) + " is not allowed (allowed: 0 < voxel <= 1 d_p)");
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
