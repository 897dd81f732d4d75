// The SDF grid on a shape with a known distance (a box): distances and normals near its
// faces, the defined answer outside the band, and a .vdb round trip.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.hpp"
#include "surface/sdf_grid.hpp"

using namespace tpms;
using namespace tpms::surface;

namespace {

// A closed, outward-oriented box mesh [lo, hi].
TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  }
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

}  // namespace

TEST(SdfGrid, DistanceAndNormalNearAFaceAreExact) {
  const TriangleMesh box = box_mesh(Vec3(-3e-4, -3e-4, -1e-3), Vec3(3e-4, 3e-4, 0.0));
  EXPECT_NEAR(box.volume(), 3.6e-10, 1e-21);
  const SdfGrid grid = SdfGrid::from_mesh(box, 5e-6, 40e-6);
  SdfGrid::Accessor acc = grid.accessor();
  for (double z : {-35e-6, -10e-6, -1e-6, 0.0, 3e-6, 17e-6, 35e-6}) {
    const SdfSample s = acc.sample(Vec3(1.3e-4, -2.1e-4, z));
    ASSERT_TRUE(s.in_band) << z;
    EXPECT_NEAR(s.distance, z, 1e-9) << z;  // a plane's distance is trilinear: exact
    EXPECT_NEAR(s.normal.z(), 1.0, 1e-9) << z;
  }
  const SdfSample far = acc.sample(Vec3(0.0, 0.0, 0.5e-3));
  EXPECT_FALSE(far.in_band);
  EXPECT_EQ(far.distance, 40e-6);
  EXPECT_EQ(far.normal, Vec3::Zero());
  const SdfSample deep = acc.sample(Vec3(0.0, 0.0, -0.5e-3));
  EXPECT_FALSE(deep.in_band);
  EXPECT_EQ(deep.distance, -40e-6);
}

TEST(SdfGrid, WritesAndReadsBackTheSameGrid) {
  const TriangleMesh box = box_mesh(Vec3(-3e-4, -3e-4, -1e-3), Vec3(3e-4, 3e-4, 0.0));
  const SdfGrid grid = SdfGrid::from_mesh(box, 5e-6, 20e-6);
  const auto path = std::filesystem::temp_directory_path() / "tpms_test_box.vdb";
  grid.write(path, "box");
  const SdfGrid back = SdfGrid::read(path);
  std::filesystem::remove(path);
  EXPECT_DOUBLE_EQ(back.voxel_size(), 5e-6);
  EXPECT_DOUBLE_EQ(back.half_width(), 20e-6);
  EXPECT_EQ(back.active_voxels(), grid.active_voxels());
  SdfGrid::Accessor a = grid.accessor(), b = back.accessor();
  const Vec3 x(0.25e-3, 0.2e-3, -7e-6);
  EXPECT_EQ(a.sample(x).distance, b.sample(x).distance);
}

TEST(SdfGrid, RefusesAFileThatIsNotAGrid) {
  const auto path = std::filesystem::temp_directory_path() / "tpms_test_not_a_grid.vdb";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("hello", f);
    std::fclose(f);
  }
  EXPECT_THROW(SdfGrid::read(path), Error);
  std::filesystem::remove(path);
}
