// The data files both codes read (benchmark, LIGGGHTS comparisons): what is written is read
// back to the bit, and a malformed file is refused with its line named.
#include <gtest/gtest.h>

#include <fstream>

#include "../dem/dem_test_support.hpp"
#include "common/error.hpp"
#include "liggghts/data_file.hpp"

namespace tpms::liggghts {
namespace {

using dem::ParticleInit;
using dem::test::scratch_dir;

TEST(LammpsData, RoundTripsToTheBit) {
  LammpsData data;
  data.density = 7980;
  data.box_lo = Vec3(-1e-3, -2e-3, -3e-3);
  data.box_hi = Vec3(1e-3, 2e-3, 3e-3);
  data.particles.push_back({7, Vec3(1.0 / 3 * 1e-4, -2.0 / 7 * 1e-5, 1e-9), 22.5e-6, false, Vec3(0.1, -1.0 / 3, 1e-17),
                            Vec3(1.0 / 7, 2, 3)});
  data.particles.push_back({3, Vec3(0, 1e-4, 2e-4), 11.25e-6, true});
  const auto path = scratch_dir("data") / "a.data";
  write_lammps_data(path, data, "round trip");
  const LammpsData back = read_lammps_data(path);
  ASSERT_EQ(back.particles.size(), 2u);
  EXPECT_EQ(back.density, data.density);
  EXPECT_EQ(back.box_lo, data.box_lo);
  EXPECT_EQ(back.box_hi, data.box_hi);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(back.particles[k].id, data.particles[k].id);
    EXPECT_EQ(back.particles[k].x, data.particles[k].x);
    EXPECT_EQ(back.particles[k].radius, data.particles[k].radius);
    EXPECT_EQ(back.particles[k].frozen, data.particles[k].frozen);
    EXPECT_EQ(back.particles[k].v, data.particles[k].v);
    EXPECT_EQ(back.particles[k].omega, data.particles[k].omega);
  }
}

TEST(LammpsData, AMalformedFileIsRefusedWithItsLine) {
  const auto path = scratch_dir("data_bad") / "b.data";
  std::ofstream(path) << "comment\n1 atoms\n2 atom types\n-1 1 xlo xhi\n-1 1 ylo yhi\n-1 1 zlo zhi\nAtoms\n"
                         "1 3 4.5e-5 7980 0 0 0\n";
  try {
    read_lammps_data(path);
    ADD_FAILURE() << "accepted atom type 3";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 8"), std::string::npos) << e.what();
  }
}

// Which type is frozen is the caller's: the source study's files (and tpms_dem export) use
// 1 frozen, 2 mobile; these tests' files the reverse, the default.
TEST(LammpsData, TypesAreMappedAsAsked) {
  LammpsData data;
  data.density = 7980;
  data.box_lo = Vec3(-1e-3, -1e-3, -1e-3);
  data.box_hi = Vec3(1e-3, 1e-3, 1e-3);
  data.particles.push_back({1, Vec3(0, 0, 0), 22.5e-6, false});
  data.particles.push_back({2, Vec3(1e-4, 0, 0), 22.5e-6, true});
  const auto path = scratch_dir("data_types") / "c.data";
  write_lammps_data(path, data, "study types", LammpsWriteTypes{2, 1});
  LammpsReadOptions study;
  study.frozen_types = {1};
  study.mobile_types = {};  // every other type
  const LammpsData back = read_lammps_data(path, study);
  EXPECT_EQ(back.type, (std::vector<int>{2, 1}));
  EXPECT_FALSE(back.particles[0].frozen);
  EXPECT_TRUE(back.particles[1].frozen);
  const LammpsData reversed = read_lammps_data(path);
  EXPECT_TRUE(reversed.particles[0].frozen);
  EXPECT_FALSE(reversed.particles[1].frozen);
}

}  // namespace
}  // namespace tpms::liggghts
