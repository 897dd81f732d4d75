#pragma once
// SplitMix64, a counter-based generator: a random number that depends on a seed and an index
// only, so results do not depend on the order or the thread that draws them.
#include <cstdint>

#include "common/vec3.hpp"

namespace tpms {

inline std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The top 53 bits as a double in [0, 1).
inline double unit_interval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

// A point uniform in [0, 1)³ drawn from (seed, counter).
inline Vec3 unit_cube_point(std::uint64_t seed, std::uint64_t counter) {
  const std::uint64_t r = splitmix64(seed ^ splitmix64(counter));
  return Vec3(unit_interval(r), unit_interval(splitmix64(r)), unit_interval(splitmix64(splitmix64(r))));
}

}  // namespace tpms
