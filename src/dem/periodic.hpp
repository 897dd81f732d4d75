#pragma once
// Periodic boundaries (docs/DESIGN.md "Periodic boundaries"): along a periodic
// axis the scene repeats with the box's length, a sphere leaving one face enters at the
// opposite one, and a pair interacts through its nearest image. Positions are wrapped into
// the box at every neighbour rebuild only, so between rebuilds a pair's image is fixed and
// the drift's displacement since the rebuild stays a true displacement.
#include <array>
#include <cmath>
#include <string>

#include "common/axes.hpp"
#include "common/error.hpp"
#include "common/vec3.hpp"
#include "dem/lane_vec3.hpp"

namespace tpms::dem {

struct PeriodicBox {
  std::array<bool, 3> axis{false, false, false};
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // the box; only its periodic axes matter

  bool any() const { return any_periodic(axis); }
  std::string axes() const { return periodic_text(axis); }  // "xy" for periodic x and y; "" when none
  // x brought into [lo, hi) along every periodic axis.
  Vec3 wrapped(Vec3 x) const {
    for (int d = 0; d < 3; ++d) {
      if (!axis[d]) continue;
      const double length = hi[d] - lo[d];
      x[d] -= length * std::floor((x[d] - lo[d]) / length);
      if (x[d] >= hi[d]) x[d] = lo[d];  // a point a round-off below lo lands on hi
    }
    return x;
  }
};

// Throws an Error naming the bad value: a periodic axis needs a box of positive, finite length.
inline void validate(const PeriodicBox& box) {
  for (int d = 0; d < 3; ++d)
    if (box.axis[d] && !(std::isfinite(box.lo[d]) && std::isfinite(box.hi[d]) && box.hi[d] > box.lo[d]))
      throw Error(std::string("periodic axis ") + static_cast<char>('x' + d) + ": the box [" +
                  std::to_string(box.lo[d]) + ", " + std::to_string(box.hi[d]) +
                  "] m must have a finite, positive length");
}

// The minimum image of a relative position: d − L·round(d / L) along each periodic axis, with
// L = 0 and 1/L = 0 along the others, so one function serves every subset of axes and an open
// axis keeps its bits (d − 0·0 = d). round() is by the 1.5·2⁵² trick, which the IEEE additions of
// the scalar code and of the lanes do alike (no fused or reassociated operations in the
// kernel's file), so a lane gives the bits of its pair computed alone.
struct MinimumImage {
  double period[3] = {0.0, 0.0, 0.0}, inv_period[3] = {0.0, 0.0, 0.0};

  MinimumImage() = default;
  explicit MinimumImage(const PeriodicBox& box) {
    for (int d = 0; d < 3; ++d)
      if (box.axis[d]) period[d] = box.hi[d] - box.lo[d], inv_period[d] = 1.0 / period[d];
  }
  template <class T>
  static T nearest_integer(T y) {
    constexpr double kShift = 6755399441055744.0;  // 1.5·2⁵²: y + kShift rounds y to an integer for |y| < 2⁵¹
    return (y + kShift) - kShift;
  }
  template <class T>
  T along(int d, T v) const {
    return v - period[d] * nearest_integer(v * inv_period[d]);
  }
  // Only the periodic axes are touched (an open one would keep its bits anyway): the pair
  // kernel's cost is per periodic axis.
  template <class T>
  V3<T> operator()(V3<T> v) const {
    if (period[0] != 0.0) v.x = along(0, v.x);
    if (period[1] != 0.0) v.y = along(1, v.y);
    if (period[2] != 0.0) v.z = along(2, v.z);
    return v;
  }
  Vec3 operator()(Vec3 v) const {
    for (int d = 0; d < 3; ++d)
      if (period[d] != 0.0) v[d] = along(d, v[d]);
    return v;
  }
};

}  // namespace tpms::dem
