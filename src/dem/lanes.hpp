#pragma once
// Lanes: contacts computed side by side, one contact per lane (GCC vector extension), so
// the pair kernel runs the contact law on several pairs per instruction. Lanes holds eight
// doubles: one AVX-512 register (two AVX2 ones); the same bits as four, and the evacuation
// 1.08-1.18x faster (docs/BENCHMARKS.md "Eight lanes"). FloatLanes holds sixteen floats in
// the same 64 bytes: the pair kernel of `[run] precision = "mixed"` (docs/DESIGN.md
// "Precision"). The law is written once over a number type T, which is double (one contact:
// walls, tests), Lanes or FloatLanes; its constants are converted to scalar_of<T>, and
// this file gives the few functions that law needs beyond + − × ÷.
//
// Every lane operation is the IEEE operation of the scalar code (no fused multiply-add,
// sqrt and ÷ correctly rounded), so a lane gives the same bits as its scalar type,
// whichever instruction set the kernel runs on.
#include <cmath>
#include <cstdint>

namespace tpms::dem {

inline constexpr int kLanes = 8;
typedef double Lanes __attribute__((vector_size(kLanes * sizeof(double))));
typedef std::int64_t LaneMask __attribute__((vector_size(kLanes * sizeof(double))));
inline constexpr int kFloatLanes = 16;
typedef float FloatLanes __attribute__((vector_size(kFloatLanes * sizeof(float))));
typedef std::int32_t FloatLaneMask __attribute__((vector_size(kFloatLanes * sizeof(float))));

// The scalar a number type is made of, which its constants take, and its lane count.
template <class T>
struct Scalar {
  using type = double;
  static constexpr int lanes = 1;
};
template <>
struct Scalar<Lanes> {
  using type = double;
  static constexpr int lanes = kLanes;
};
template <>
struct Scalar<FloatLanes> {
  using type = float;
  static constexpr int lanes = kFloatLanes;
};
template <class T>
using scalar_of = typename Scalar<T>::type;
template <class T>
inline constexpr int lanes_in = Scalar<T>::lanes;

template <class T>
T broadcast(double a) {
  if constexpr (lanes_in<T> == 1) return a;
  else return T{} + scalar_of<T>(a);
}

// The lanes v[0..n), built in one piece: filling lanes one at a time would make each fill
// wait for the register's previous contents.
template <class T>
T lanes_of(const scalar_of<T>* v) {
  T out;
  __builtin_memcpy(&out, v, sizeof out);
  return out;
}
inline Lanes lanes_of(const double* v) { return lanes_of<Lanes>(v); }

inline double sqrt_of(double a) { return std::sqrt(a); }
// Element by element: compiled to one packed square root (the kernel's file is built with
// -fno-math-errno, so no lane needs a library call).
inline Lanes sqrt_of(Lanes a) {
  for (int l = 0; l < kLanes; ++l) a[l] = __builtin_sqrt(a[l]);
  return a;
}
inline FloatLanes sqrt_of(FloatLanes a) {
  for (int l = 0; l < kFloatLanes; ++l) a[l] = __builtin_sqrtf(a[l]);
  return a;
}

inline double abs_of(double a) { return std::abs(a); }
inline Lanes abs_of(Lanes a) {  // clears the sign bit, as fabs does
  return reinterpret_cast<Lanes>(reinterpret_cast<LaneMask>(a) & INT64_MAX);
}
inline FloatLanes abs_of(FloatLanes a) {
  return reinterpret_cast<FloatLanes>(reinterpret_cast<FloatLaneMask>(a) & INT32_MAX);
}

// Whether m holds in any lane.
inline bool any(bool m) { return m; }
template <class Mask>
bool any(Mask m) {
  for (int l = 0; l < static_cast<int>(sizeof m / sizeof m[0]); ++l)
    if (m[l]) return true;
  return false;
}

// m ? a : b, per lane for lanes (m from a lane comparison).
inline double select(bool m, double a, double b) { return m ? a : b; }
inline Lanes select(LaneMask m, Lanes a, Lanes b) { return m ? a : b; }
inline FloatLanes select(FloatLaneMask m, FloatLanes a, FloatLanes b) { return m ? a : b; }

}  // namespace tpms::dem
