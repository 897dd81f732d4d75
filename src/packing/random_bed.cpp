#include "packing/random_bed.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>

#include "common/buckets.hpp"
#include "common/error.hpp"
#include "common/splitmix.hpp"

namespace tpms::packing {
namespace {

// Sums in fixed blocks, then the blocks in order: the same bits for any thread count.
template <class F>
double ordered_sum(std::size_t n, F term) {
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<double> partial(blocks, 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < blocks; ++b) {
    double s = 0.0;
    for (std::size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) s += term(i);
    partial[b] = s;
  }
  double total = 0.0;
  for (double s : partial) total += s;
  return total;
}

// Harmonic soft spheres of diameters d in a periodic box (reduced units: lengths in d_p, unit
// stiffness and mass; d = 1 for a bed of one size), with a Verlet list of skin `skin`. A pair
// overlaps by δ = (d_i + d_j)/2 − r.
class SoftSpheres {
 public:
  SoftSpheres(std::vector<Vec3> x, std::vector<double> d, const Vec3& box, double skin)
      : x_(std::move(x)), d_(std::move(d)), box_(box), skin_(skin) {
    const double d_max = *std::max_element(d_.begin(), d_.end());
    for (int k = 0; k < 3; ++k) {
      cells_[k] = std::max(1, static_cast<int>(std::floor(box_[k] / (d_max + skin_))));
    }
    rebuild();
  }

  const std::vector<Vec3>& positions() const { return x_; }
  std::size_t size() const { return x_.size(); }

  Vec3 separation(std::size_t i, std::size_t j) const {  // minimum image of x_i − x_j
    Vec3 d = x_[i] - x_[j];
    for (int k = 0; k < 3; ++k) d[k] -= box_[k] * std::round(d[k] / box_[k]);
    return d;
  }

  // Forces of all overlaps; returns the deepest overlap, as a fraction of the pair's smaller diameter.
  double forces(std::vector<Vec3>& f) const {
    double deepest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : deepest)
    for (std::size_t i = 0; i < x_.size(); ++i) {
      Vec3 sum = Vec3::Zero();
      for (int n = start_[i]; n < start_[i + 1]; ++n) {
        const int j = neighbours_[n];
        const Vec3 d = separation(i, j);
        const double r2 = d.squaredNorm(), contact = 0.5 * (d_[i] + d_[j]);
        if (r2 >= contact * contact) continue;
        const double r = std::sqrt(r2);
        deepest = std::max(deepest, (contact - r) / std::min(d_[i], d_[j]));
        if (r > 0.0) sum += ((contact - r) / r) * d;
        else sum += Vec3(1.0, 0.0, 0.0) * (i < static_cast<std::size_t>(neighbours_[n]) ? 1.0 : -1.0);
      }
      f[i] = sum;
    }
    return deepest;
  }

  void move(const std::vector<Vec3>& v, double dt) {
    double drift2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : drift2)
    for (std::size_t i = 0; i < x_.size(); ++i) {
      x_[i] += dt * v[i];
      drift2 = std::max(drift2, (x_[i] - x_built_[i]).squaredNorm());
    }
    if (4.0 * drift2 > skin_ * skin_) rebuild();
  }

  void wrap() {
    for (Vec3& p : x_) {
      for (int k = 0; k < 3; ++k) p[k] -= box_[k] * std::floor(p[k] / box_[k]);
    }
  }

 private:
  int cell_of(const Vec3& p, int k) const {
    const double u = p[k] / box_[k] - std::floor(p[k] / box_[k]);
    return std::min(cells_[k] - 1, static_cast<int>(u * cells_[k]));
  }

  // Cells (counting sort, so the order is fixed), then a two-pass compressed neighbour list.
  void rebuild() {
    wrap();
    x_built_ = x_;
    const std::size_t n = x_.size();
    const int ncell = cells_[0] * cells_[1] * cells_[2];
    std::vector<int> cell(n);
    for (std::size_t i = 0; i < n; ++i)
      cell[i] = (cell_of(x_[i], 2) * cells_[1] + cell_of(x_[i], 1)) * cells_[0] + cell_of(x_[i], 0);
    const Buckets by_cell = bucket_by(ncell, n, [&](std::size_t i) { return cell[i]; });
    const std::vector<int>& cell_start = by_cell.start;
    const std::vector<int>& sorted = by_cell.items;

    const auto visit = [&](std::size_t i, auto&& emit) {
      const int c0 = cell_of(x_[i], 0), c1 = cell_of(x_[i], 1), c2 = cell_of(x_[i], 2);
      // With fewer than three cells on an axis, wrapped offsets repeat: visit each once.
      int span[3];
      for (int k = 0; k < 3; ++k) span[k] = std::min(3, cells_[k]);
      for (int a = 0; a < span[2]; ++a)
        for (int b = 0; b < span[1]; ++b)
          for (int d = 0; d < span[0]; ++d) {
            const int z = (c2 + a - (span[2] == 3 ? 1 : 0) + cells_[2]) % cells_[2];
            const int y = (c1 + b - (span[1] == 3 ? 1 : 0) + cells_[1]) % cells_[1];
            const int xx = (c0 + d - (span[0] == 3 ? 1 : 0) + cells_[0]) % cells_[0];
            const int c = (z * cells_[1] + y) * cells_[0] + xx;
            for (int s = cell_start[c]; s < cell_start[c + 1]; ++s) {
              const std::size_t j = sorted[s];
              const double reach = 0.5 * (d_[i] + d_[j]) + skin_;
              if (j != i && separation(i, j).squaredNorm() < reach * reach) emit(static_cast<int>(j));
            }
          }
    };
    start_.assign(n + 1, 0);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      int count = 0;
      visit(i, [&](int) { ++count; });
      start_[i + 1] = count;
    }
    for (std::size_t i = 0; i < n; ++i) start_[i + 1] += start_[i];
    neighbours_.resize(start_[n]);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      int at = start_[i];
      visit(i, [&](int j) { neighbours_[at++] = j; });
    }
  }

  std::vector<Vec3> x_, x_built_;
  std::vector<double> d_;
  Vec3 box_;
  double skin_;
  int cells_[3];
  std::vector<int> start_, neighbours_;
};

std::vector<double> half(const std::vector<double>& d) {
  std::vector<double> r(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) r[i] = 0.5 * d[i];
  return r;
}

}  // namespace

Bed pack_random_bed(const BedOptions& o, const std::function<void(int, double)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const Vec3 size = o.box.size();
  if (!(o.diameter > 0.0)) throw Error("bed: particle diameter must be positive");
  if (!(o.packing_fraction > 0.0 && o.packing_fraction <= 0.63)) {
    throw Error("bed: packing fraction " + std::to_string(o.packing_fraction) +
                " is not allowed (allowed: 0 < phi <= 0.63, below random close packing)");
  }
  const double largest = o.sizes ? o.sizes->d_max() : o.diameter;
  if ((size.array() < 4.0 * largest).any()) {
    throw Error("bed: the box must be at least 4 of the largest particle diameters along every axis");
  }
  if (!(o.max_overlap > 0.0 && o.max_overlap < 0.5)) {
    throw Error("bed: max overlap must be in (0, 0.5) of the diameter");
  }
  const Vec3 box = size / o.diameter;  // reduced units from here on
  const double sphere = std::numbers::pi / 6.0;
  // Diameters: all 1; or drawn one by one (counters 3i + 2, beside the positions' 3i + 1)
  // until their volume reaches φ of the box's.
  std::vector<double> diameter;
  if (!o.sizes || o.sizes->d_min() == o.sizes->d_max()) {  // one size (a table of one nonzero size too)
    const double d = o.sizes ? o.sizes->d_max() / o.diameter : 1.0;
    diameter.assign(static_cast<std::size_t>(std::llround(o.packing_fraction * box.prod() / (sphere * d * d * d))), d);
  } else {
    for (double volume = 0.0; volume < o.packing_fraction * box.prod();) {
      diameter.push_back(o.sizes->draw(o.seed, 3 * diameter.size() + 2) / o.diameter);
      volume += sphere * diameter.back() * diameter.back() * diameter.back();
    }
  }
  const std::size_t count = diameter.size();
  std::vector<Vec3> start(count);
  for (std::size_t i = 0; i < count; ++i) {
    start[i] = box.cwiseProduct(unit_cube_point(o.seed, 3 * i + 1));
  }
  // Stored in slabs of one d_p (z, then y, then x) so that neighbours sit close in memory;
  // spheres move less than a diameter while relaxing, so once is enough.
  const auto slab = [](const Vec3& p) {
    return std::array<long, 3>{std::lround(std::floor(p.z())), std::lround(std::floor(p.y())),
                               std::lround(std::floor(p.x()))};
  };
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return slab(start[a]) < slab(start[b]); });
  std::vector<Vec3> sorted_start(count);
  std::vector<double> sorted_diameter(count);
  for (std::size_t k = 0; k < count; ++k) {
    sorted_start[k] = start[order[k]];
    sorted_diameter[k] = diameter[order[k]];
  }

  // FIRE 2.0 (Guénolé et al. 2020, semi-implicit Euler variant) on the harmonic overlap
  // energy: below jamming its minimum has no overlap, and FIRE reaches it far faster than
  // plain relaxation. The power is taken before the kick, with v and F at the same time: a
  // power taken after it is biased positive, never triggers a stop, and the bed then
  // oscillates without end.
  SoftSpheres spheres(std::move(sorted_start), sorted_diameter, box, 0.3);
  std::vector<Vec3> v(count, Vec3::Zero()), f(count);
  constexpr double kDtStart = 0.1, kDtMax = 0.5, kDtMin = 0.002, kAlphaStart = 0.25;
  constexpr int kDelay = 20;
  double dt = kDtStart, alpha = kAlphaStart;
  const double target = 0.9 * o.max_overlap;
  int positive = 0, it = 0;
  double deepest = spheres.forces(f);
  for (; it < o.max_iterations && deepest > target; ++it) {
    const double power = ordered_sum(count, [&](std::size_t i) { return f[i].dot(v[i]); });
    if (power > 0.0) {
      if (++positive > kDelay) {
        dt = std::min(1.1 * dt, kDtMax);
        alpha *= 0.99;
      }
    } else {
      positive = 0;
      if (it > kDelay) dt = std::max(0.5 * dt, kDtMin);
      alpha = kAlphaStart;
      spheres.move(v, -0.5 * dt);  // back half a step: the uphill overshoot
      std::fill(v.begin(), v.end(), Vec3::Zero());
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < count; ++i) v[i] += dt * f[i];
    const double v2 = ordered_sum(count, [&](std::size_t i) { return v[i].squaredNorm(); });
    const double f2 = ordered_sum(count, [&](std::size_t i) { return f[i].squaredNorm(); });
    const double scale = f2 > 0.0 ? alpha * std::sqrt(v2 / f2) : 0.0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < count; ++i) v[i] = (1.0 - alpha) * v[i] + scale * f[i];
    spheres.move(v, dt);
    deepest = spheres.forces(f);
    if (progress && it % 200 == 0) progress(it, deepest);
  }
  if (deepest > target) {
    throw Error("bed: relaxation did not converge in " + std::to_string(o.max_iterations) + " steps (deepest overlap " +
                std::to_string(deepest) + " of the smaller diameter)");
  }
  spheres.wrap();
  Bed bed;
  bed.diameter = o.diameter;
  bed.largest_diameter = largest;
  bed.centres.reserve(count);
  for (const Vec3& p : spheres.positions()) bed.centres.push_back(o.box.lo + o.diameter * p);
  bed.diameters.reserve(count);
  for (const double d : sorted_diameter) bed.diameters.push_back(o.diameter * d);
  bed.stats.count = count;
  bed.stats.packing_fraction =
      sphere * ordered_sum(count, [&](std::size_t i) { return std::pow(sorted_diameter[i], 3); }) / box.prod();
  bed.stats.set(bed_contacts(bed.centres, half(bed.diameters), o.box, {true, true, true}, o.diameter));
  bed.stats.iterations = it;
  bed.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return bed;
}

}  // namespace tpms::packing
