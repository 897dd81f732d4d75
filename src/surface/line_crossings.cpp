#include "surface/line_crossings.hpp"

#include <cmath>

namespace tpms::surface {

std::vector<LineCrossing> line_crossings(const std::function<double(const Vec3&)>& field, const Box& box,
                                         double spacing, double tolerance) {
  std::vector<LineCrossing> out;
  const Vec3 size = box.size();
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int nu = std::max(1, static_cast<int>(std::lround(size[u] / spacing)));
    const int nv = std::max(1, static_cast<int>(std::lround(size[v] / spacing)));
    const int nw = std::max(1, static_cast<int>(std::lround(size[axis] / spacing)));
    const double hu = size[u] / nu, hv = size[v] / nv, hw = size[axis] / nw;
    for (int i = 0; i < nu; ++i) {
      for (int j = 0; j < nv; ++j) {
        Vec3 p = box.lo;
        p[u] += (i + 0.5) * hu;
        p[v] += (j + 0.5) * hv;
        double f0 = field(p);
        for (int k = 1; k <= nw; ++k) {
          Vec3 q = p;
          q[axis] = box.lo[axis] + k * hw;
          const double f1 = field(q);
          if ((f0 < 0.0) != (f1 < 0.0)) {
            Vec3 a = p, b = q;
            const bool a_negative = f0 < 0.0;
            while ((b - a).norm() > tolerance) {
              const Vec3 m = 0.5 * (a + b);
              if ((field(m) < 0.0) == a_negative) a = m;
              else b = m;
            }
            out.push_back({0.5 * (a + b), axis});
          }
          p = q;
          f0 = f1;
        }
      }
    }
  }
  return out;
}

}  // namespace tpms::surface
