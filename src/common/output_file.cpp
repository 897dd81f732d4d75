#include "common/output_file.hpp"

#include <unistd.h>

#include <system_error>

#include "common/error.hpp"

namespace tpms {

namespace fs = std::filesystem;

void check_writable(const fs::path& target) {
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw Error("cannot write '" + target.string() + "': directory '" + dir.string() +
                "' does not exist");
  }
  if (fs::is_directory(target, ec)) {
    throw Error("cannot write '" + target.string() + "': it is a directory");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw Error("cannot write '" + target.string() + "': directory '" + dir.string() +
                "' is not writable");
  }
}

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  check_writable(target);
  fs::path tmp = target;
  tmp += ".part" + std::to_string(::getpid());
  try {
    write(tmp);
    fs::rename(tmp, target);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace tpms
