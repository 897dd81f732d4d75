#include "common/distance_transform.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace tpms {
namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();

// One line: d[q] = min_p (q - p)^2 + f[p], the minimising p's label carried along. v holds the
// lower envelope's parabolas, z the boundaries between them (z[j] where parabola j begins).
void transform_line(const std::vector<float>& f, const std::vector<int>& label_in, int n, std::vector<float>& d,
                    std::vector<int>& label_out, std::vector<int>& v, std::vector<double>& z) {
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
    std::fill_n(label_out.begin(), static_cast<std::size_t>(n), -1);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (j < k && z[j + 1] < q) ++j;
    const int p = v[j];
    d[q] = static_cast<float>(static_cast<double>(q - p) * (q - p) + f[p]);
    label_out[q] = label_in[p];
  }
}

}  // namespace

std::vector<int> nearest_seed(const std::array<int, 3>& n, std::vector<int> label) {
  const std::size_t count = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  std::vector<float> dist(count);
  for (std::size_t i = 0; i < count; ++i) dist[i] = label[i] >= 0 ? 0.0f : kFar;
  const int longest = std::max({n[0], n[1], n[2]});
  std::vector<float> f(longest), d(longest);
  std::vector<int> in(longest), out(longest), v(longest);
  std::vector<double> z(longest);
  const std::array<std::size_t, 3> stride{1, static_cast<std::size_t>(n[0]), static_cast<std::size_t>(n[0]) * n[1]};
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (int u2 = 0; u2 < n[a2]; ++u2)
      for (int u1 = 0; u1 < n[a1]; ++u1) {
        const std::size_t start = u1 * stride[a1] + u2 * stride[a2];
        for (int q = 0; q < n[axis]; ++q) {
          const std::size_t i = start + q * stride[axis];
          f[q] = dist[i];
          in[q] = label[i];
        }
        transform_line(f, in, n[axis], d, out, v, z);
        for (int q = 0; q < n[axis]; ++q) {
          const std::size_t i = start + q * stride[axis];
          dist[i] = d[q];
          label[i] = out[q];
        }
      }
  }
  return label;
}

}  // namespace tpms
