#pragma once
// Openings (docs/OPENINGS.md): for every trapped sphere of a scene, the narrowest gap between
// wall surfaces on its widest way out of the box, found from the geometry alone, before any
// run. A sphere whose exit width is below its own diameter can never leave (its pocket is
// sealed); one a few diameters wide jams by arching unless something breaks the arches.
//
// On a voxel grid over the box (edge `voxel`): g, the distance from each voxel centre to the
// nearest wall sphere's surface (among the nearest centres of the voxel and of its 26
// neighbours, found by an exact Euclidean distance transform of the voxels that hold wall
// centres, common/distance_transform.hpp); b, the largest g that a path from the voxel to a box
// face can keep everywhere (a widest-path flood from the faces); and each trapped sphere's
// pocket, the voxel its centre reaches by climbing g (steepest ascent over the 26 neighbours)
// to a local maximum, the pocket's core. The sphere's exit width is 2 b of that core; where b
// equals the core's own g (no gap on the way out narrower than the pocket itself: it opens onto
// a face) it is open, +infinity. Good to about two voxels in width.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "common/vec3.hpp"
#include "packing/scene.hpp"
#include "surface/box.hpp"

namespace tpms::packing {

struct WallSpheres {
  std::vector<Vec3> x;
  std::vector<double> radius;
};

struct OpeningsGrid {
  std::array<int, 3> n{};  // voxels along x, y, z
  double voxel = 0.0;      // m
};

// Exit widths (m) of the spheres centred at `trapped`, +infinity for those whose pocket opens
// onto a box face. `progress(stage)` names each stage as it starts.
std::vector<double> exit_widths(const surface::Box& box, const WallSpheres& wall, const std::vector<Vec3>& trapped,
                                double voxel, OpeningsGrid* grid = nullptr,
                                const std::function<void(const std::string&)>& progress = {});

// The scene's trapped spheres, its wall spheres and its removal box (the cell or array box,
// a part's bounding box); voxel_over_d in units of the scene's d_p.
std::vector<double> exit_widths(const Scene& scene, double voxel_over_d, OpeningsGrid* grid = nullptr,
                                const std::function<void(const std::string&)>& progress = {});

}  // namespace tpms::packing
