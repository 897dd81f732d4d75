#pragma once
// A subset of the axes x, y, z (the periodic axes of a scene), and its name: {true, true,
// false} is "xy", none is "".
#include <array>
#include <string>

namespace tpms {

inline bool any_periodic(const std::array<bool, 3>& axes) { return axes[0] || axes[1] || axes[2]; }

inline std::string periodic_text(const std::array<bool, 3>& axes) {
  std::string s;
  for (int d = 0; d < 3; ++d)
    if (axes[d]) s += static_cast<char>('x' + d);
  return s;
}

}  // namespace tpms
