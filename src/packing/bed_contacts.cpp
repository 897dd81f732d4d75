#include "packing/bed_contacts.hpp"

#include <algorithm>
#include <cmath>

#include "common/buckets.hpp"

namespace tpms::packing {

BedContacts bed_contacts(const std::vector<Vec3>& x, const std::vector<double>& radius, const surface::Box& box,
                         const std::array<bool, 3>& periodic, double diameter) {
  BedContacts out;
  const std::size_t n = x.size();
  if (n == 0) return out;
  const Vec3 size = box.size();
  const double reach = 1.01 * 2.0 * *std::max_element(radius.begin(), radius.end());
  long long dims[3];
  for (int a = 0; a < 3; ++a) dims[a] = std::clamp<long long>(static_cast<long long>(size[a] / reach), 1, 256);
  const auto cell_of = [&](const Vec3& p, int a) {
    return std::clamp<long long>(static_cast<long long>((p[a] - box.lo[a]) / size[a] * dims[a]), 0, dims[a] - 1);
  };
  const Buckets by_cell = bucket_by(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]), n, [&](std::size_t i) {
    return static_cast<int>((cell_of(x[i], 0) * dims[1] + cell_of(x[i], 1)) * dims[2] + cell_of(x[i], 2));
  });
  // The cells next to cell c along axis a: c − 1, c, c + 1, wrapped along a periodic axis, each
  // once (a periodic axis of one or two cells has fewer).
  const auto around = [&](long long c, int a) {
    std::vector<long long> cells;
    for (long long u = c - 1; u <= c + 1; ++u) {
      long long w = u;
      if (periodic[a]) w = (u % dims[a] + dims[a]) % dims[a];
      if (w >= 0 && w < dims[a] && std::find(cells.begin(), cells.end(), w) == cells.end()) cells.push_back(w);
    }
    return cells;
  };
  double deepest = 0.0, overlap_sum = 0.0;
  std::size_t near = 0, touching = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (const long long u : around(cell_of(x[i], 0), 0))
      for (const long long v : around(cell_of(x[i], 1), 1))
        for (const long long w : around(cell_of(x[i], 2), 2)) {
          const std::size_t c = static_cast<std::size_t>((u * dims[1] + v) * dims[2] + w);
          for (int k = by_cell.start[c]; k < by_cell.start[c + 1]; ++k) {
            const std::size_t j = by_cell.items[k];
            if (j <= i) continue;
            Vec3 d = x[i] - x[j];
            for (int a = 0; a < 3; ++a)
              if (periodic[a]) d[a] -= size[a] * std::round(d[a] / size[a]);
            const double r = d.norm(), touch = radius[i] + radius[j];
            near += r < 1.01 * touch;
            if (r < touch) {
              ++touching;
              overlap_sum += (touch - r) / diameter;
              deepest = std::max(deepest, (touch - r) / (2.0 * std::min(radius[i], radius[j])));
            }
          }
        }
  }
  out.deepest_overlap = deepest;
  out.mean_coordination = 2.0 * static_cast<double>(near) / static_cast<double>(n);
  out.contacts_per_sphere = 2.0 * static_cast<double>(touching) / static_cast<double>(n);
  out.mean_overlap = touching ? overlap_sum / static_cast<double>(touching) : 0.0;
  return out;
}

}  // namespace tpms::packing
