#pragma once
// Lanes: kLanes doubles computed side by side, one contact per lane (GCC vector extension),
// so the pair kernel runs the contact law on several pairs per instruction. Eight: one
// AVX-512 register (two AVX2 ones); the same bits as four, and the evacuation 1.08-1.18x
// faster (docs/BENCHMARKS.md "Eight lanes"). The law is
// written once over a number type T, which is double (one contact: walls, tests) or Lanes;
// this file gives both the few functions that law needs beyond + − × ÷.
//
// Every lane operation is the IEEE operation of the scalar code (no fused multiply-add,
// sqrt and ÷ correctly rounded), so a lane gives the same bits as double, whichever
// instruction set the kernel runs on.
#include <cmath>
#include <cstdint>

namespace tpms::dem {

inline constexpr int kLanes = 8;
typedef double Lanes __attribute__((vector_size(kLanes * sizeof(double))));
typedef std::int64_t LaneMask __attribute__((vector_size(kLanes * sizeof(double))));

template <class T>
T broadcast(double a);
template <>
inline double broadcast<double>(double a) {
  return a;
}
template <>
inline Lanes broadcast<Lanes>(double a) {
  return Lanes{} + a;
}

// The lanes v[0..kLanes), built in one piece: filling lanes one at a time would make each
// fill wait for the register's previous contents.
inline Lanes lanes_of(const double* v) {
  Lanes out;
  __builtin_memcpy(&out, v, sizeof out);
  return out;
}

inline double sqrt_of(double a) { return std::sqrt(a); }
// Element by element: compiled to one packed square root (the kernel's file is built with
// -fno-math-errno, so no lane needs a library call).
inline Lanes sqrt_of(Lanes a) {
  for (int l = 0; l < kLanes; ++l) a[l] = __builtin_sqrt(a[l]);
  return a;
}

inline double abs_of(double a) { return std::abs(a); }
inline Lanes abs_of(Lanes a) {  // clears the sign bit, as fabs does
  return reinterpret_cast<Lanes>(reinterpret_cast<LaneMask>(a) & INT64_MAX);
}

// Whether m holds in any lane.
inline bool any(bool m) { return m; }
inline bool any(LaneMask m) {
  for (int l = 0; l < kLanes; ++l)
    if (m[l]) return true;
  return false;
}

// m ? a : b, per lane for Lanes (m from a lane comparison).
inline double select(bool m, double a, double b) { return m ? a : b; }
inline Lanes select(LaneMask m, Lanes a, Lanes b) { return m ? a : b; }

}  // namespace tpms::dem
