#include "surface/volume_fractions.hpp"

#include <vector>

#include "common/splitmix.hpp"

namespace tpms::surface {

VolumeFractions volume_fractions(const Shell& shell, const Box& box, int n, std::uint64_t seed) {
  const Vec3 h = box.size() / n;
  std::vector<std::uint64_t> wall(n, 0), side_a(n, 0);
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const std::uint64_t index = (static_cast<std::uint64_t>(i) * n + j) * n + k;
        const Vec3 jitter = unit_cube_point(seed, 3 * index);
        const Vec3 x = box.lo + h.cwiseProduct(Vec3(i, j, k) + jitter);
        switch (shell.classify(x)) {
          case Region::Wall: ++wall[i]; break;
          case Region::SideA: ++side_a[i]; break;
          case Region::SideB: break;
        }
      }
    }
  }
  VolumeFractions out;
  out.points = static_cast<std::uint64_t>(n) * n * n;
  std::uint64_t w = 0, a = 0;
  for (int i = 0; i < n; ++i) {
    w += wall[i];
    a += side_a[i];
  }
  out.wall = static_cast<double>(w) / out.points;
  out.side_a = static_cast<double>(a) / out.points;
  out.side_b = 1.0 - out.wall - out.side_a;
  return out;
}

}  // namespace tpms::surface
