#pragma once
// Two scenes hold the same bed, to the bit: particles, trapped count, shell levels and config
// (a scene written and read back, or exported to LIGGGHTS and imported again).
#include <gtest/gtest.h>

#include "packing/scene.hpp"

namespace tpms::packing::test {

inline void expect_same_scene(const Scene& back, const Scene& scene) {
  EXPECT_EQ(config::to_toml(back.config), config::to_toml(scene.config));
  EXPECT_EQ(back.id, scene.id);
  EXPECT_EQ(back.x, scene.x);  // %.17g and HDF5 read back to the same double
  EXPECT_EQ(back.radius, scene.radius);
  EXPECT_EQ(back.role, scene.role);
  EXPECT_EQ(back.v, scene.v);
  EXPECT_EQ(back.omega, scene.omega);
  EXPECT_EQ(back.counts.trapped, scene.counts.trapped);
  EXPECT_EQ(back.c2, scene.c2);
  EXPECT_EQ(back.c3, scene.c3);
}

}  // namespace tpms::packing::test
