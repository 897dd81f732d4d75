#pragma once
// Numbers written into files that are read back (configs, LIGGGHTS inputs): the shortest text
// that reads back as the same double (1e-06, not 9.9999999999999995e-07).
#include <charconv>
#include <string>

namespace tpms {

inline std::string exact(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

}  // namespace tpms
