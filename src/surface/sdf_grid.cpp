// The only translation unit that includes OpenVDB (slow to compile).
#include "surface/sdf_grid.hpp"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>

#include <cmath>
#include <mutex>

#include "common/error.hpp"
#include "common/output_file.hpp"

namespace tpms::surface {

namespace {
void initialize_openvdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}
constexpr const char* kGridName = "shell_sdf";
// The grid is stored in millimetres: OpenVDB refuses transforms whose scale determinant is
// below its tolerance (a 10 µm voxel in metres has 1e-15), and slicers/viewers expect mm.
constexpr double kMillimetresPerMetre = 1e3;
}  // namespace

struct SdfGrid::Impl {
  openvdb::FloatGrid::Ptr grid;
  double voxel = 0.0;
  double half_width = 0.0;
};

struct SdfGrid::Accessor::Impl {
  openvdb::FloatGrid::ConstAccessor accessor;
  double voxel;
  double half_width;
};

SdfGrid SdfGrid::from_mesh(const TriangleMesh& mesh, double voxel_size, double half_width) {
  if (!(voxel_size > 0.0) || !(half_width >= voxel_size)) {
    throw Error("SDF grid needs voxel > 0 and a band at least one voxel wide, got voxel " +
                std::to_string(voxel_size * 1e6) + " um, band " +
                std::to_string(half_width * 1e6) + " um");
  }
  initialize_openvdb();
  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) {
    const Vec3 mm = v * kMillimetresPerMetre;
    points.emplace_back(mm.x(), mm.y(), mm.z());
  }
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  const auto xform =
      openvdb::math::Transform::createLinearTransform(voxel_size * kMillimetresPerMetre);
  // One extra voxel beyond the requested band so that every trilinear stencil within
  // half_width of the surface has all eight corners active.
  const float band_voxels = static_cast<float>(half_width / voxel_size + 1.0);
  auto impl = std::make_shared<Impl>();
  impl->grid = openvdb::tools::meshToSignedDistanceField<openvdb::FloatGrid>(
      *xform, points, triangles, {}, band_voxels, band_voxels);
  impl->grid->setName(kGridName);
  impl->grid->setGridClass(openvdb::GRID_LEVEL_SET);
  impl->voxel = voxel_size;
  impl->half_width = half_width;
  impl->grid->insertMeta("half_width_m", openvdb::DoubleMetadata(half_width));
  return SdfGrid(impl);
}

SdfGrid SdfGrid::read(const std::filesystem::path& path) {
  initialize_openvdb();
  auto impl = std::make_shared<Impl>();
  try {
    openvdb::io::File file(path.string());
    file.open();
    openvdb::GridBase::Ptr base = file.readGrid(kGridName);
    file.close();
    impl->grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  } catch (const openvdb::Exception& e) {
    throw Error("'" + path.string() + "' is not a shell SDF grid: " + e.what());
  }
  if (!impl->grid) throw Error("'" + path.string() + "' holds no float grid '" + kGridName + "'");
  impl->voxel = impl->grid->voxelSize()[0] / kMillimetresPerMetre;
  const auto meta = impl->grid->getMetadata<openvdb::DoubleMetadata>("half_width_m");
  if (!meta) throw Error("'" + path.string() + "' lacks the half_width_m metadata");
  impl->half_width = meta->value();
  return SdfGrid(impl);
}

void SdfGrid::write(const std::filesystem::path& path, const std::string& description) const {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    openvdb::GridPtrVec grids{impl_->grid};
    openvdb::io::File file(tmp.string());
    openvdb::MetaMap meta;
    meta.insertMeta("description", openvdb::StringMetadata(description));
    file.write(grids, meta);
    file.close();
  });
}

double SdfGrid::voxel_size() const { return impl_->voxel; }
double SdfGrid::half_width() const { return impl_->half_width; }
std::size_t SdfGrid::active_voxels() const { return impl_->grid->activeVoxelCount(); }
std::size_t SdfGrid::memory_bytes() const { return impl_->grid->memUsage(); }

SdfGrid::Accessor::Accessor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SdfGrid::Accessor::~Accessor() = default;
SdfGrid::Accessor::Accessor(Accessor&&) noexcept = default;

SdfGrid::Accessor SdfGrid::accessor() const {
  return Accessor(std::unique_ptr<Accessor::Impl>(
      new Accessor::Impl{impl_->grid->getConstAccessor(), impl_->voxel, impl_->half_width}));
}

SdfSample SdfGrid::Accessor::sample(const Vec3& x) {
  // Voxel values sit at integer index coordinates (OpenVDB's cell-centred convention).
  const Vec3 u = x / impl_->voxel;  // index space: the same in metres and millimetres
  const Vec3 base = u.array().floor();
  const Vec3 w = u - base;
  const openvdb::Coord c0(static_cast<int>(base.x()), static_cast<int>(base.y()),
                          static_cast<int>(base.z()));
  float v[2][2][2];
  bool active = true;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) {
        active &= impl_->accessor.probeValue(c0.offsetBy(i, j, k), v[i][j][k]);
      }
  // Trilinear interpolant and its exact gradient.
  const double x0 = 1.0 - w.x(), y0 = 1.0 - w.y(), z0 = 1.0 - w.z();
  double value = 0.0;
  Vec3 grad = Vec3::Zero();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) {
        const double wx = i ? w.x() : x0, wy = j ? w.y() : y0, wz = k ? w.z() : z0;
        const double s = v[i][j][k] / kMillimetresPerMetre;
        value += wx * wy * wz * s;
        grad.x() += (i ? 1.0 : -1.0) * wy * wz * s;
        grad.y() += (j ? 1.0 : -1.0) * wx * wz * s;
        grad.z() += (k ? 1.0 : -1.0) * wx * wy * s;
      }
  if (!active || grad.squaredNorm() == 0.0) {
    return {value < 0.0 ? -impl_->half_width : impl_->half_width, Vec3::Zero(), false};
  }
  return {value, grad.normalized(), true};
}

}  // namespace tpms::surface
