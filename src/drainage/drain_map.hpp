#pragma once
// tpms_dem drain-map's work (docs/DRAIN_MAP.md): a scene config's void space, voxelised and
// classed under gravity for one build direction or many, with the powder's measured rules.
#include <filesystem>
#include <string>
#include <vector>

#include "config/scene_config.hpp"
#include "drainage/drain_classes.hpp"
#include "drainage/pockets.hpp"
#include "drainage/rules.hpp"

namespace tpms::drainage {

// What stays for one build direction.
struct Retained {
  Vec3 up;
  std::string label;                           // as the user named it ("[001]"), or the direction
  std::array<std::size_t, kClasses> voxels{};  // per VoxelClass
  std::size_t void_voxels() const { return voxels[1] + voxels[2] + voxels[3] + voxels[4]; }
  std::size_t retained_voxels() const { return voxels[2] + voxels[3] + voxels[4]; }
  double retained_percent() const {
    return void_voxels() ? 100.0 * static_cast<double>(retained_voxels()) / static_cast<double>(void_voxels()) : 0.0;
  }
};

// The counts of each class.
Retained count_classes(const std::vector<VoxelClass>& classes, const Vec3& up, const std::string& label);

// The map's band (drain-map --band): the same build direction mapped again at the two ends of
// the band of widths the rule's packings measured (docs/DRAIN_MAP.md, "The band"): at the
// width where every packing clogged (the least that stays) and where every one flowed (the
// most).
struct Band {
  double clog_width_dp = 0.0, flow_width_dp = 0.0;
  Retained at_clog, at_flow;
  std::vector<std::uint8_t> stays;       // per voxel: at how many of the two widths its powder stays
  std::size_t uncertain_voxels() const;  // those that stay at one of the two: a coin toss
  // The mean retention over a critical width spread as the packings measured it, its flowing
  // share rising linearly from 0 at the clog width to 1/2 at w_c and to 1 at the flow width:
  // the trapezoid rule over the three maps, (R_clog + 2 R_wc + R_flow) / 4.
  double expected_percent(const Retained& at_critical) const {
    return 0.25 * (at_clog.retained_percent() + 2.0 * at_critical.retained_percent() + at_flow.retained_percent());
  }
};

// The band from the two ends' maps (the same grid and direction).
Band band_of(const Rule& rule, const std::vector<VoxelClass>& at_clog, const std::vector<VoxelClass>& at_flow,
             const Retained& direction);

// The powder's mass in a volume of void (kg): the bed's packing fraction times the solid density.
double powder_mass(const config::SceneConfig& config, double volume);

// N directions spread near-uniformly over the sphere (a Fibonacci lattice), the first +z.
std::vector<Vec3> sphere_directions(int n);

// summary.json: the scene, the rule used, the voxel, the retained volume and mass by class,
// the largest regions, (if more than one direction was searched) the ranking's best, and the
// band where one was mapped.
void write_summary(const std::filesystem::path& path, const config::SceneConfig& config, const Rule& rule,
                   const voxel::VoxelGrid& grid, const Retained& map, const std::vector<Region>& regions,
                   const std::vector<Retained>& ranking, const Band* band, double seconds);

// The ranking of build directions as CSV, best (least retained) first.
void write_ranking(const std::filesystem::path& path, const config::SceneConfig& config, double voxel_volume,
                   const std::vector<Retained>& ranking);

// The map as VTK image data (ParaView: one cell per voxel, the class as UInt8, metres), with the
// band's "stays" (0, 1, 2: at how many of its two widths the powder stays) where one was mapped.
void write_vti(const std::filesystem::path& path, const voxel::VoxelGrid& grid, const std::vector<VoxelClass>& classes,
               const Band* band = nullptr);

// The powder that stays as a sparse OpenVDB Int32 grid "class" (the retained voxels active with
// their class, millimetres); the VTI has every class.
void write_vdb(const std::filesystem::path& path, const voxel::VoxelGrid& grid, const std::vector<VoxelClass>& classes,
               const std::string& description);

}  // namespace tpms::drainage
