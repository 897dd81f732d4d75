#include "common/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include <system_error>

#include "common/error.hpp"

namespace tpms {

namespace fs = std::filesystem;

void check_writable(const fs::path& target) {
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw Error("cannot write '" + target.string() + "': directory '" + dir.string() + "' does not exist");
  }
  if (fs::is_directory(target, ec)) {
    throw Error("cannot write '" + target.string() + "': it is a directory");
  }
  // Try it for real (permission bits alone say nothing to root or on read-only mounts).
  fs::path probe = target;
  probe += ".probe" + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    throw Error("cannot write '" + target.string() + "': " + std::strerror(errno));
  }
  ::close(fd);
  ::unlink(probe.c_str());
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

void write_file_atomically(const fs::path& target, const std::function<void(std::FILE*)>& write) {
  write_atomically(target, [&](const fs::path& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) throw Error("cannot write '" + target.string() + "': " + std::strerror(errno));
    try {
      write(f);
    } catch (...) {
      std::fclose(f);
      throw;
    }
    const bool failed = std::ferror(f) != 0;
    if (std::fclose(f) != 0 || failed) throw Error("cannot write '" + target.string() + "' (disk full?)");
  });
}

void write_text_atomically(const fs::path& target, const std::string& text) {
  write_atomically(target, [&](const fs::path& tmp) {
    std::ofstream out(tmp);
    out << text;
    if (!out.flush()) throw Error("cannot write '" + tmp.string() + "'");
  });
}

}  // namespace tpms
