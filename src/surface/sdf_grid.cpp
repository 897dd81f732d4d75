// The only translation unit that includes OpenVDB (slow to compile).
#include "surface/sdf_grid.hpp"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <cmath>
#include <mutex>

#include "common/error.hpp"
#include "common/output_file.hpp"
#include "surface/mesh_distance.hpp"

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
                std::to_string(voxel_size * 1e6) + " um, band " + std::to_string(half_width * 1e6) + " um");
  }
  initialize_openvdb();
  // OpenVDB's mesh adapter takes points in index space (mm / voxel in mm).
  const double voxel_mm = voxel_size * kMillimetresPerMetre;
  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) {
    const Vec3 index = v * (kMillimetresPerMetre / voxel_mm);
    points.emplace_back(index.x(), index.y(), index.z());
  }
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  const auto xform = openvdb::math::Transform::createLinearTransform(voxel_mm);
  // Two extra voxels beyond the requested band so that every sampling stencil (trilinear
  // corners and their central differences) within half_width of the surface is active.
  const float band_voxels = static_cast<float>(half_width / voxel_size + 2.0);
  // No renormalisation: it smooths bumps from self-intersecting input (ours is checked free
  // of them) by an eikonal update that leaves interior values up to ~1.5 µm off the exact
  // distance, enough to tilt the wall normal by several degrees.
  const openvdb::tools::QuadAndTriangleDataAdapter<openvdb::Vec3s, openvdb::Vec3I> adapter(points, triangles);
  auto impl = std::make_shared<Impl>();
  impl->grid = openvdb::tools::meshToVolume<openvdb::FloatGrid>(adapter, *xform, band_voxels, band_voxels,
                                                                openvdb::tools::DISABLE_RENORMALIZATION);
  // Exact magnitudes: OpenVDB's band expansion gives far voxels the distance to a nearby
  // triangle, not always the nearest; its signs (inside/outside) are kept.
  const MeshDistance distance(mesh);
  std::vector<openvdb::FloatTree::LeafNodeType*> leaves;
  impl->grid->tree().getNodes(leaves);
#pragma omp parallel for schedule(dynamic, 16)
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    for (auto it = leaves[i]->beginValueOn(); it; ++it) {
      const openvdb::Vec3d mm = xform->indexToWorld(it.getCoord());
      const double exact = distance(Vec3(mm.x(), mm.y(), mm.z()) / kMillimetresPerMetre);
      it.setValue(static_cast<float>(std::copysign(exact * kMillimetresPerMetre, *it)));
    }
  }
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

TriangleMesh SdfGrid::isosurface(double level) const {
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(*impl_->grid, points, triangles, quads, level * kMillimetresPerMetre, 0.0);
  TriangleMesh mesh;
  mesh.vertices.reserve(points.size());
  for (const openvdb::Vec3s& p : points) mesh.vertices.push_back(Vec3(p.x(), p.y(), p.z()) / kMillimetresPerMetre);
  const auto index = [](unsigned v) { return static_cast<int>(v); };
  for (const openvdb::Vec3I& t : triangles) mesh.triangles.push_back({index(t[0]), index(t[1]), index(t[2])});
  for (const openvdb::Vec4I& q : quads) {
    mesh.triangles.push_back({index(q[0]), index(q[1]), index(q[2])});
    mesh.triangles.push_back({index(q[0]), index(q[2]), index(q[3])});
  }
  if (mesh.volume() < 0.0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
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
  const openvdb::Coord c0(static_cast<int>(base.x()), static_cast<int>(base.y()), static_cast<int>(base.z()));
  // The 4×4×4 block around the cell: its inner 2×2×2 corners give the distance, and their
  // central differences the gradient (second-order, continuous across voxels, unlike the
  // gradient of the trilinear interpolant).
  float v[4][4][4];
  bool active = true;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        const bool corner = (i == 0 || i == 3) + (j == 0 || j == 3) + (k == 0 || k == 3) >= 2;
        if (corner) continue;  // no central difference needs these
        active &= impl_->accessor.probeValue(c0.offsetBy(i - 1, j - 1, k - 1), v[i][j][k]);
      }
  double value = 0.0;
  Vec3 grad = Vec3::Zero();
  for (int i = 1; i < 3; ++i)
    for (int j = 1; j < 3; ++j)
      for (int k = 1; k < 3; ++k) {
        const double weight =
            (i == 2 ? w.x() : 1.0 - w.x()) * (j == 2 ? w.y() : 1.0 - w.y()) * (k == 2 ? w.z() : 1.0 - w.z());
        value += weight * v[i][j][k];
        grad += weight *
                Vec3(v[i + 1][j][k] - v[i - 1][j][k], v[i][j + 1][k] - v[i][j - 1][k], v[i][j][k + 1] - v[i][j][k - 1]);
      }
  value /= kMillimetresPerMetre;
  if (!active || grad.squaredNorm() == 0.0) {
    return {value < 0.0 ? -impl_->half_width : impl_->half_width, Vec3::Zero(), false};
  }
  return {value, grad.normalized(), true};
}

}  // namespace tpms::surface
