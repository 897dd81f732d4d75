#pragma once
// The space a part's powder may fill, voxelised (docs/DRAIN_MAP.md): the box of a scene config
// (a built-in cell or array, or a user's part) on a grid of cubic voxels, each void where its
// centre lies on the powder's side: a TPMS shell's kept side, or outside a part's solid. The
// same geometry the DEM scenes are carved from (packing::make_scene).
#include <cstdint>
#include <vector>

#include "config/scene_config.hpp"
#include "voxel/voxel_grid.hpp"

namespace tpms::drainage {

struct VoidSpace {
  voxel::VoxelGrid grid;
  std::vector<std::uint8_t> is_void;  // per voxel: 1 void, 0 solid or the other side
  // The solid's boundary: the solid voxels that share a face with a void one, and the distance
  // (m) from each one's centre to the void (the surface), for clearances finer than a voxel.
  std::vector<std::uint32_t> boundary;
  std::vector<float> depth;
};

// voxel (m) > 0. The part's solid (if any) is read through a signed-distance grid of the same voxel.
VoidSpace void_space(const config::SceneConfig& config, double voxel);

// A void mask alone: the surface taken halfway between a boundary voxel's centre and its void
// neighbour's (depth half a voxel).
VoidSpace void_space(const voxel::VoxelGrid& grid, std::vector<std::uint8_t> is_void);

}  // namespace tpms::drainage
