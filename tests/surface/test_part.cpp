// A user's part (PHYSICS.md §5.8): a closed, outward-oriented binary STL is read with its box;
// empty, open, inside-out, self-intersecting, ASCII and changed files are refused in one line
// naming the problem; the part's solid classifies points as the carving rule asks.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "surface/part.hpp"
#include "surface/part_solid.hpp"
#include "surface/stl.hpp"

namespace tpms::surface {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("tpms_part_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// The cube [lo, lo + edge]^3 (metres), outward-oriented, appended to mesh.
void add_cube(TriangleMesh& mesh, const Vec3& lo, double edge) {
  const int base = static_cast<int>(mesh.vertices.size());
  for (int k = 0; k < 8; ++k) mesh.vertices.push_back(lo + edge * Vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1));
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    mesh.triangles.push_back({base + f[0], base + f[1], base + f[2]});
    mesh.triangles.push_back({base + f[0], base + f[2], base + f[3]});
  }
}

std::string refusal(const fs::path& stl) {
  try {
    load_part(stl);
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  return "accepted";
}

TEST(Part, AClosedOutwardCubeIsReadWithItsBox) {
  const fs::path dir = scratch();
  TriangleMesh cube;
  add_cube(cube, Vec3(-0.5e-3, -0.5e-3, 0.0), 1e-3);
  write_binary_stl(dir / "cube.stl", cube, "cube");
  const auto part = load_part(dir / "cube.stl");
  EXPECT_EQ(part->mesh.triangles.size(), 12u);
  EXPECT_NEAR(part->mesh.volume(), 1e-9, 1e-15);
  // Moved so that its box is centred on the origin.
  EXPECT_NEAR((part->shift - Vec3(0.0, 0.0, -0.5e-3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((part->box.lo - Vec3(-0.5e-3, -0.5e-3, -0.5e-3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((part->box.hi - Vec3(0.5e-3, 0.5e-3, 0.5e-3)).norm(), 0.0, 1e-12);
  EXPECT_EQ(part->fingerprint.size(), 16u);
  EXPECT_TRUE(part->source.is_absolute());
  // The same file again has the same fingerprint; another file does not pass for it.
  EXPECT_EQ(load_part(dir / "cube.stl", part->fingerprint)->fingerprint, part->fingerprint);
  TriangleMesh bigger;
  add_cube(bigger, Vec3::Zero(), 2e-3);
  write_binary_stl(dir / "cube.stl", bigger, "cube");
  try {
    load_part(dir / "cube.stl", part->fingerprint);
    ADD_FAILURE() << "a changed STL passed for the packed one";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has changed since the scene was packed"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Part, BadStlsAreRefusedNamingTheProblem) {
  const fs::path dir = scratch();
  TriangleMesh cube;
  add_cube(cube, Vec3::Zero(), 1e-3);

  write_binary_stl(dir / "empty.stl", TriangleMesh{}, "empty");
  EXPECT_NE(refusal(dir / "empty.stl").find("has no triangles"), std::string::npos) << refusal(dir / "empty.stl");

  TriangleMesh open = cube;
  open.triangles.pop_back();
  write_binary_stl(dir / "open.stl", open, "open");
  EXPECT_NE(refusal(dir / "open.stl").find("is open: 3 edges have a triangle on one side only"), std::string::npos)
      << refusal(dir / "open.stl");

  TriangleMesh inside_out = cube;
  for (auto& t : inside_out.triangles) std::swap(t[1], t[2]);
  write_binary_stl(dir / "inside_out.stl", inside_out, "inside out");
  EXPECT_NE(refusal(dir / "inside_out.stl").find("is inside-out"), std::string::npos)
      << refusal(dir / "inside_out.stl");

  TriangleMesh two = cube;  // two closed cubes that overlap: each fine, together crossing
  add_cube(two, Vec3(0.5e-3, 0.5e-3, 0.5e-3), 1e-3);
  write_binary_stl(dir / "crossing.stl", two, "crossing");
  EXPECT_NE(refusal(dir / "crossing.stl").find("self-intersects"), std::string::npos) << refusal(dir / "crossing.stl");

  TriangleMesh flat = cube;  // a sliver of no area: three distinct corners on a line
  flat.vertices.push_back(Vec3(0.5e-3, 0.0, 0.0));
  flat.triangles.push_back({0, 8, 1});
  flat.triangles.push_back({1, 8, 0});
  write_binary_stl(dir / "flat.stl", flat, "flat");
  EXPECT_NE(refusal(dir / "flat.stl").find("triangle 12 has no area"), std::string::npos) << refusal(dir / "flat.stl");

  TriangleMesh touching = cube;  // a second cube sharing one corner with the first
  add_cube(touching, Vec3(1e-3, 1e-3, 1e-3), 1e-3);
  write_binary_stl(dir / "touching.stl", touching, "touching");
  EXPECT_NE(refusal(dir / "touching.stl").find("has a vertex where pieces of the surface touch"), std::string::npos)
      << refusal(dir / "touching.stl");

  TriangleMesh nested = cube;  // an outward cube inside another: no volume is bounded
  add_cube(nested, Vec3(0.25e-3, 0.25e-3, 0.25e-3), 0.5e-3);
  write_binary_stl(dir / "nested.stl", nested, "nested");
  EXPECT_NE(refusal(dir / "nested.stl").find("does not bound a volume"), std::string::npos)
      << refusal(dir / "nested.stl");

  TriangleMesh not_a_number = cube;
  not_a_number.vertices[3].x() = std::nan("");
  write_binary_stl(dir / "nan.stl", not_a_number, "nan");
  EXPECT_NE(refusal(dir / "nan.stl").find("has a corner that is not a finite number"), std::string::npos)
      << refusal(dir / "nan.stl");

  TriangleMesh apart = cube;  // two cubes apart are a part of two pieces, accepted
  add_cube(apart, Vec3(2e-3, 0.0, 0.0), 1e-3);
  write_binary_stl(dir / "apart.stl", apart, "apart");
  EXPECT_EQ(refusal(dir / "apart.stl"), "accepted");

  // An ASCII STL of the cube (OpenSCAD's default export) reads as the binary one does; a
  // malformed one is refused naming its line.
  {
    std::ofstream ascii(dir / "ascii.stl");
    ascii << "solid cube\n";
    for (const auto& t : cube.triangles) {
      ascii << " facet normal 0 0 0\n  outer loop\n";
      for (const int v : t) {
        char line[96];
        std::snprintf(line, sizeof line, "   vertex %.9g %.9g %.9g\n", static_cast<float>(cube.vertices[v].x() * 1e3),
                      static_cast<float>(cube.vertices[v].y() * 1e3), static_cast<float>(cube.vertices[v].z() * 1e3));
        ascii << line;
      }
      ascii << "  endloop\n endfacet\n";
    }
    ascii << "endsolid cube\n";
  }
  write_binary_stl(dir / "binary.stl", cube, "cube");
  const auto from_ascii = load_part(dir / "ascii.stl");
  const auto from_binary = load_part(dir / "binary.stl");
  EXPECT_EQ(from_ascii->mesh.triangles, from_binary->mesh.triangles);
  EXPECT_EQ(from_ascii->mesh.vertices, from_binary->mesh.vertices);
  std::ofstream(dir / "bad_ascii.stl") << "solid cube\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                                          "   vertex 1 zero 0\n";
  EXPECT_NE(refusal(dir / "bad_ascii.stl").find("line 5: 'zero' is not a coordinate"), std::string::npos)
      << refusal(dir / "bad_ascii.stl");
  std::ofstream(dir / "cut_ascii.stl") << "solid cube\n facet normal 0 0 1\n";
  EXPECT_NE(refusal(dir / "cut_ascii.stl").find("where 'outer loop' was expected"), std::string::npos)
      << refusal(dir / "cut_ascii.stl");
  EXPECT_NE(refusal(dir / "missing.stl").find("cannot open STL"), std::string::npos);
  fs::remove_all(dir);
}

TEST(PartSolid, OutsideIsThePowdersTheWallIsWithinTInsideDeeperIsDeleted) {
  const fs::path dir = scratch();
  TriangleMesh cube;
  add_cube(cube, Vec3::Zero(), 1e-3);
  write_binary_stl(dir / "cube.stl", cube, "cube");
  const auto part = load_part(dir / "cube.stl");
  const double t = 100e-6, voxel = 10e-6;
  const PartSolid solid(*part, t, 90e-6, voxel);
  // The cube, centred on the origin: its top face at z = 0.5 mm.
  EXPECT_EQ(solid.classify(Vec3(0, 0, 0)), Region::SideB);        // 0.5 mm deep
  EXPECT_EQ(solid.classify(Vec3(0, 0, 0.45e-3)), Region::Wall);   // 50 µm below the top face
  EXPECT_EQ(solid.classify(Vec3(0, 0, 0.35e-3)), Region::SideB);  // 150 µm below it
  EXPECT_EQ(solid.classify(Vec3(0, 0, 0.52e-3)), Region::SideA);  // above it
  EXPECT_EQ(solid.classify(Vec3(-0.8e-3, 0, 0)), Region::SideA);  // far outside, beyond the band
  // Depths: exact at the voxels, trilinear between; on a flat face exact everywhere.
  EXPECT_NEAR(solid.side_distance(Vec3(0, 0, 0.45e-3), Region::SideA, 90e-6), 50e-6, 1e-9);
  EXPECT_NEAR(solid.side_distance(Vec3(0, 0, 0.45e-3), Region::SideB, 90e-6), 50e-6, 1e-9);
  EXPECT_EQ(solid.side_distance(Vec3(0, 0, 0.52e-3), Region::SideA, 90e-6), 0.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tpms::surface
