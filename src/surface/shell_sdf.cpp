#include "surface/shell_sdf.hpp"

namespace tpms::surface {

SdfGrid shell_sdf(const TriangleMesh& mesh, const Shell& shell, const Box& clip, const ShellSdfOptions& options,
                  RefinementStats* stats) {
  const TriangleMesh fine = refine_towards_shell(mesh, shell, clip, options.max_turn, options.max_levels, stats);
  return SdfGrid::from_mesh(fine, options.voxel, options.half_width);
}

}  // namespace tpms::surface
