#pragma once
// The SDF wall of a shell (--wall sdf): its mesh, refined towards the smooth shell so that
// facet normals turn by at most `max_turn` between neighbours, voxelised by OpenVDB. The
// STL that is printed and this wall are the same mesh; the wall only follows it more finely.
#include "surface/sdf_grid.hpp"
#include "surface/shell_mesh_refinement.hpp"

namespace tpms::surface {

struct ShellSdfOptions {
  double voxel = 15e-6;       // m
  double half_width = 30e-6;  // m, narrow band on both sides (≥ R + skin for d_p = 45 µm)
  double max_turn = 0.06;     // rad (3.4°) between the wall normals at an edge's ends
  int max_levels = 3;
};

SdfGrid shell_sdf(const TriangleMesh& mesh, const Shell& shell, const Box& clip, const ShellSdfOptions& options,
                  RefinementStats* stats = nullptr);

}  // namespace tpms::surface
