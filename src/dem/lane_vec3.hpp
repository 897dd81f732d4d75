#pragma once
// A 3-vector over the contact law's number type T (double, Lanes or FloatLanes, lanes.hpp): the law is
// written once over V3<T>. Sums run left to right (x, then y, then z), as LIGGGHTS' vector
// helpers compute them.
#include <type_traits>

#include "common/vec3.hpp"
#include "dem/lanes.hpp"

namespace tpms::dem {

template <class T>
struct V3 {
  T x, y, z;

  V3& operator+=(const V3& b) {
    x += b.x;
    y += b.y;
    z += b.z;
    return *this;
  }
  V3& operator-=(const V3& b) {
    x -= b.x;
    y -= b.y;
    z -= b.z;
    return *this;
  }
  V3 operator-() const { return {-x, -y, -z}; }
};

template <class T>
V3<T> operator+(const V3<T>& a, const V3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
// s is T or double (a constant shared by every lane).
template <class T, class S>
V3<T> operator*(const S& s, const V3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T, class S>
V3<T> operator*(const V3<T>& a, const S& s) {
  return {a.x * s, a.y * s, a.z * s};
}
template <class T>
T dot(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
T squared_norm(const V3<T>& a) {
  return dot(a, a);
}
template <class T>
V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T, class M>
V3<T> select(const M& m, const V3<T>& a, const V3<T>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

inline V3<double> to_v3(const Vec3& a) { return {a.x(), a.y(), a.z()}; }
inline Vec3 to_vec3(const V3<double>& a) { return Vec3(a.x, a.y, a.z); }

// Two Lanes rounded to the sixteen floats of FloatLanes, lo first: two packed conversions.
inline FloatLanes narrow(Lanes lo, Lanes hi) {
  typedef float Half __attribute__((vector_size(kLanes * sizeof(float))));
  const Half l = __builtin_convertvector(lo, Half), h = __builtin_convertvector(hi, Half);
  return __builtin_shufflevector(l, h, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
}

// Lane l holds a[kStride · index[l]], rounded to T's scalar (FloatLanes: gathered in double,
// then rounded eight at a time).
template <class T = Lanes, int kStride = 1>
T gather(const double* a, const int* index) {
  if constexpr (std::is_same_v<T, FloatLanes>) {
    return narrow(gather<Lanes, kStride>(a, index), gather<Lanes, kStride>(a, index + kLanes));
  } else {
    double v[lanes_in<T>];
    for (int l = 0; l < lanes_in<T>; ++l) v[l] = a[kStride * index[l]];
    return lanes_of<T>(v);
  }
}
template <class T = Lanes>
V3<T> gather(const Vec3* a, const int* index) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 is three packed doubles");
  const double* d = a->data();
  return {gather<T, 3>(d, index), gather<T, 3>(d + 1, index), gather<T, 3>(d + 2, index)};
}
template <class T>
Vec3 lane(const V3<T>& a, int l) {
  return Vec3(a.x[l], a.y[l], a.z[l]);
}

}  // namespace tpms::dem
