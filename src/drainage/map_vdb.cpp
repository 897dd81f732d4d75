// OpenVDB is confined to this file (its headers are slow to compile).
#include <openvdb/openvdb.h>

#include "common/output_file.hpp"
#include "drainage/drain_map.hpp"

namespace tpms::drainage {

void write_vdb(const std::filesystem::path& path, const voxel::VoxelGrid& grid, const std::vector<VoxelClass>& classes,
               const std::string& description) {
  openvdb::initialize();
  constexpr double kMillimetresPerMetre = 1000.0;
  openvdb::Int32Grid::Ptr g = openvdb::Int32Grid::create(0);
  g->setName("class");
  const double h = grid.voxel() * kMillimetresPerMetre;
  openvdb::math::Transform::Ptr t = openvdb::math::Transform::createLinearTransform(h);
  const Vec3 origin = (grid.lo() + 0.5 * grid.voxel() * Vec3::Ones()) * kMillimetresPerMetre;  // voxel (0,0,0)'s centre
  t->postTranslate(openvdb::Vec3d(origin[0], origin[1], origin[2]));
  g->setTransform(t);
  g->insertMeta("classes",
                openvdb::StringMetadata("active: 2 pocket, 3 throat, 4 enclosed; inactive (0): solid or drains"));
  openvdb::Int32Grid::Accessor a = g->getAccessor();
  for (std::size_t v = 0; v < grid.count(); ++v) {
    if (classes[v] == VoxelClass::Solid || classes[v] == VoxelClass::Drains) continue;
    const std::array<int, 3> c = grid.cell(v);
    a.setValue(openvdb::Coord(c[0], c[1], c[2]), static_cast<int>(classes[v]));
  }
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    openvdb::io::File file(tmp.string());
    openvdb::MetaMap meta;
    meta.insertMeta("description", openvdb::StringMetadata(description));
    file.write(openvdb::GridPtrVec{g}, meta);
    file.close();
  });
}

}  // namespace tpms::drainage
