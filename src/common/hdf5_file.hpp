#pragma once
// A thin owner of an HDF5 file (C API) for the project's own files: the scene and the
// snapshots. Datasets are 1-D arrays or N×3 arrays of vectors, addressed by path
// ("particles/x", groups made as needed); attributes are scalars on the root group.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/vec3.hpp"

namespace tpms {

// Whether the HDF5 library is a thread-safe build, which several threads may call at once (the
// realizations of an ensemble write their snapshots each from its own thread).
bool hdf5_thread_safe();

class Hdf5File {
 public:
  // Creates (truncating) a file to write; throws Error naming the path on failure.
  static Hdf5File create(const std::filesystem::path& path);
  // Opens a file to read; throws Error "'path' is not an HDF5 file" and the like.
  static Hdf5File open(const std::filesystem::path& path);
  Hdf5File(Hdf5File&& other) noexcept;
  Hdf5File& operator=(Hdf5File&&) = delete;
  ~Hdf5File();

  void write(const std::string& name, const std::vector<double>& values);
  void write(const std::string& name, const std::vector<std::int64_t>& values);
  void write(const std::string& name, const std::vector<std::uint8_t>& values);
  void write(const std::string& name, const std::vector<Vec3>& values);
  void set(const std::string& name, double value);
  void set(const std::string& name, std::int64_t value);
  void set(const std::string& name, const std::string& value);

  bool has_dataset(const std::string& name) const;
  bool has_attribute(const std::string& name) const;
  std::vector<double> read_doubles(const std::string& name) const;
  std::vector<std::int64_t> read_int64(const std::string& name) const;
  std::vector<std::uint8_t> read_uint8(const std::string& name) const;
  std::vector<Vec3> read_vec3(const std::string& name) const;
  double get_double(const std::string& name) const;
  std::int64_t get_int(const std::string& name) const;
  std::string get_string(const std::string& name) const;

  const std::filesystem::path& path() const { return path_; }

 private:
  Hdf5File(std::int64_t id, std::filesystem::path path) : id_(id), path_(std::move(path)) {}
  std::int64_t id_;
  std::filesystem::path path_;
};

}  // namespace tpms
