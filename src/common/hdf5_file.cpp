#include "common/hdf5_file.hpp"

#include <hdf5.h>

#include "common/error.hpp"

namespace tpms {

bool hdf5_thread_safe() {
  hbool_t safe = 0;
  return H5is_library_threadsafe(&safe) >= 0 && safe;
}

namespace {

// The library's own error printing is off: every failure becomes one Error line.
void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

// Closes an HDF5 handle on scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw Error("'" + path.string() + "': " + what);
}

template <class T>
void write_array(hid_t file, const std::filesystem::path& path, const std::string& name, hid_t type, const T* data,
                 hsize_t rows, int columns) {
  const hsize_t dims[2] = {rows, static_cast<hsize_t>(columns)};
  Handle space{H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), H5Sclose};
  Handle lcpl{H5Pcreate(H5P_LINK_CREATE), H5Pclose};
  H5Pset_create_intermediate_group(lcpl.id, 1);
  Handle set{H5Dcreate2(file, name.c_str(), type, space.id, lcpl.id, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  if (set.id < 0 || (rows > 0 && H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0))
    fail(path, "cannot write dataset " + name);
}

template <class T>
std::vector<T> read_array(hid_t file, const std::filesystem::path& path, const std::string& name, hid_t type,
                          int columns) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) fail(path, "no dataset " + name);
  Handle set{H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose};
  Handle space{H5Dget_space(set.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  hsize_t dims[2] = {0, 1};
  if (set.id < 0 || rank != (columns == 1 ? 1 : 2) || H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0 ||
      (columns > 1 && dims[1] != static_cast<hsize_t>(columns)))
    fail(path, "dataset " + name + " has the wrong shape");
  std::vector<T> out(dims[0] * static_cast<hsize_t>(columns));
  if (!out.empty() && H5Dread(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(path, "cannot read dataset " + name);
  return out;
}

Handle open_attribute(hid_t file, const std::filesystem::path& path, const std::string& name) {
  if (H5Aexists(file, name.c_str()) <= 0) fail(path, "no attribute " + name);
  return Handle{H5Aopen(file, name.c_str(), H5P_DEFAULT), H5Aclose};
}

void write_attribute(hid_t file, const std::filesystem::path& path, const std::string& name, hid_t type,
                     const void* value) {
  if (H5Aexists(file, name.c_str()) > 0) H5Adelete(file, name.c_str());
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attr{H5Acreate2(file, name.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0 || H5Awrite(attr.id, type, value) < 0) fail(path, "cannot write attribute " + name);
}

}  // namespace

Hdf5File Hdf5File::create(const std::filesystem::path& path) {
  quiet();
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) fail(path, "cannot create an HDF5 file");
  return Hdf5File(id, path);
}

Hdf5File Hdf5File::open(const std::filesystem::path& path) {
  quiet();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) fail(path, "not an HDF5 file");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) fail(path, "cannot open the HDF5 file");
  return Hdf5File(id, path);
}

Hdf5File::Hdf5File(Hdf5File&& other) noexcept : id_(other.id_), path_(std::move(other.path_)) { other.id_ = -1; }

Hdf5File::~Hdf5File() {
  if (id_ >= 0) H5Fclose(id_);
}

void Hdf5File::write(const std::string& name, const std::vector<double>& v) {
  write_array(id_, path_, name, H5T_NATIVE_DOUBLE, v.data(), v.size(), 1);
}
void Hdf5File::write(const std::string& name, const std::vector<std::int64_t>& v) {
  write_array(id_, path_, name, H5T_NATIVE_INT64, v.data(), v.size(), 1);
}
void Hdf5File::write(const std::string& name, const std::vector<std::uint8_t>& v) {
  write_array(id_, path_, name, H5T_NATIVE_UINT8, v.data(), v.size(), 1);
}
void Hdf5File::write(const std::string& name, const std::vector<Vec3>& v) {
  // Vec3 is three packed doubles (Eigen fixed-size, no padding).
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  write_array(id_, path_, name, H5T_NATIVE_DOUBLE, v.empty() ? nullptr : v[0].data(), v.size(), 3);
}

void Hdf5File::set(const std::string& name, double value) {
  write_attribute(id_, path_, name, H5T_NATIVE_DOUBLE, &value);
}
void Hdf5File::set(const std::string& name, std::int64_t value) {
  write_attribute(id_, path_, name, H5T_NATIVE_INT64, &value);
}
void Hdf5File::set(const std::string& name, const std::string& value) {
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, value.size() + 1);
  write_attribute(id_, path_, name, type.id, value.c_str());
}

bool Hdf5File::has_dataset(const std::string& name) const { return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0; }
bool Hdf5File::has_attribute(const std::string& name) const { return H5Aexists(id_, name.c_str()) > 0; }

std::vector<double> Hdf5File::read_doubles(const std::string& name) const {
  return read_array<double>(id_, path_, name, H5T_NATIVE_DOUBLE, 1);
}
std::vector<std::int64_t> Hdf5File::read_int64(const std::string& name) const {
  return read_array<std::int64_t>(id_, path_, name, H5T_NATIVE_INT64, 1);
}
std::vector<std::uint8_t> Hdf5File::read_uint8(const std::string& name) const {
  return read_array<std::uint8_t>(id_, path_, name, H5T_NATIVE_UINT8, 1);
}
std::vector<Vec3> Hdf5File::read_vec3(const std::string& name) const {
  const std::vector<double> flat = read_array<double>(id_, path_, name, H5T_NATIVE_DOUBLE, 3);
  std::vector<Vec3> out(flat.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return out;
}

double Hdf5File::get_double(const std::string& name) const {
  Handle attr = open_attribute(id_, path_, name);
  double v = 0.0;
  if (H5Aread(attr.id, H5T_NATIVE_DOUBLE, &v) < 0) fail(path_, "attribute " + name + " is not a number");
  return v;
}
std::int64_t Hdf5File::get_int(const std::string& name) const {
  Handle attr = open_attribute(id_, path_, name);
  std::int64_t v = 0;
  if (H5Aread(attr.id, H5T_NATIVE_INT64, &v) < 0) fail(path_, "attribute " + name + " is not an integer");
  return v;
}
std::string Hdf5File::get_string(const std::string& name) const {
  Handle attr = open_attribute(id_, path_, name);
  Handle type{H5Aget_type(attr.id), H5Tclose};
  if (H5Tget_class(type.id) != H5T_STRING) fail(path_, "attribute " + name + " is not a string");
  std::string v(H5Tget_size(type.id), '\0');
  if (H5Aread(attr.id, type.id, v.data()) < 0) fail(path_, "cannot read attribute " + name);
  v.resize(v.find('\0') == std::string::npos ? v.size() : v.find('\0'));
  return v;
}

}  // namespace tpms
