#pragma once
// The one exception type of the project: its message is a single line a user can act on.
#include <stdexcept>
#include <string>

namespace tpms {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tpms
