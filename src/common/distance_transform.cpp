#include "common/distance_transform.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace tpms {
namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();

// One line: d[q] = min_p (q - p)^2 + f[p], the minimising p's label carried along. v holds the
// lower envelope's parabolas, z the boundaries between them (z[j] where parabola j begins).
// Without labels (label_in empty) only the distances.
void transform_line(const std::vector<float>& f, const std::vector<int>& label_in, int n, std::vector<float>& d,
                    std::vector<int>& label_out, std::vector<int>& v, std::vector<double>& z) {
  const bool labels = !label_in.empty();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kFar) continue;
    if (k < 0) {  // the first parabola holds from -infinity
      v[0] = q;
      z[0] = -std::numeric_limits<double>::infinity();
      k = 0;
      continue;
    }
    const double fq = static_cast<double>(f[q]) + static_cast<double>(q) * q;
    double s;
    for (;;) {  // ends at k = 0 at the latest: z[0] is -infinity
      const int p = v[k];
      s = (fq - (static_cast<double>(f[p]) + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    v[++k] = q;
    z[k] = s;
  }
  if (k < 0) {
    std::fill_n(d.begin(), static_cast<std::size_t>(n), kFar);
    if (labels) std::fill_n(label_out.begin(), static_cast<std::size_t>(n), -1);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (j < k && z[j + 1] < q) ++j;
    const int p = v[j];
    d[q] = static_cast<float>(static_cast<double>(q - p) * (q - p) + f[p]);
    if (labels) label_out[q] = label_in[p];
  }
}


// The three passes over the lines of each axis in turn, the lines of a pass spread over the
// threads (each line is independent, so the result does not depend on their number); label
// (if not empty) carried along.
void transform(const std::array<int, 3>& n, std::vector<float>& dist, std::vector<int>& label) {
  const bool labels = !label.empty();
  const int longest = std::max({n[0], n[1], n[2]});
  const std::array<std::size_t, 3> stride{1, static_cast<std::size_t>(n[0]), static_cast<std::size_t>(n[0]) * n[1]};
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    const std::int64_t lines = static_cast<std::int64_t>(n[a1]) * n[a2];
#pragma omp parallel
    {
      std::vector<float> f(longest), d(longest);
      std::vector<int> in(labels ? longest : 0), out(labels ? longest : 0), v(longest);
      std::vector<double> z(longest);
#pragma omp for schedule(static)
      for (std::int64_t line = 0; line < lines; ++line) {
        const std::size_t start = (line % n[a1]) * stride[a1] + (line / n[a1]) * stride[a2];
        for (int q = 0; q < n[axis]; ++q) {
          const std::size_t i = start + q * stride[axis];
          f[q] = dist[i];
          if (labels) in[q] = label[i];
        }
        transform_line(f, in, n[axis], d, out, v, z);
        for (int q = 0; q < n[axis]; ++q) {
          const std::size_t i = start + q * stride[axis];
          dist[i] = d[q];
          if (labels) label[i] = out[q];
        }
      }
    }
  }
}

}  // namespace

std::vector<int> nearest_seed(const std::array<int, 3>& n, std::vector<int> label) {
  const std::size_t count = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  std::vector<float> dist(count);
  for (std::size_t i = 0; i < count; ++i) dist[i] = label[i] >= 0 ? 0.0f : kFar;
  transform(n, dist, label);
  return label;
}

std::vector<float> squared_distance_to_seeds(const std::array<int, 3>& n, const std::vector<std::uint8_t>& seed) {
  const std::size_t count = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  std::vector<float> dist(count);
  for (std::size_t i = 0; i < count; ++i) dist[i] = seed[i] ? 0.0f : kFar;
  std::vector<int> no_labels;
  transform(n, dist, no_labels);
  return dist;
}

}  // namespace tpms
