#pragma once
// A region of a part cut out for a full DEM run (docs/DRAIN_MAP.md, `drain-map --extract`): the
// part's solid inside a box, closed along the box's faces, as a mesh `pack --stl` takes.
#include "config/scene_config.hpp"
#include "surface/triangle_mesh.hpp"

namespace tpms::drainage {

// box in the scene's frame (m). A user's part is cut from its mesh; a built-in cell or array
// is meshed over the box (surface::mesh_shell, the shell's default resolution). Throws Error
// naming the box where it holds none of the solid or the piece is not a closed solid.
surface::TriangleMesh extract_region(const config::SceneConfig& config, const surface::Box& box);

}  // namespace tpms::drainage
