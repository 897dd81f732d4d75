#include "drainage/extract.hpp"

#include <cstdio>

#include "common/error.hpp"
#include "surface/mesh_clip.hpp"
#include "surface/part.hpp"
#include "surface/shell_mesher.hpp"

namespace tpms::drainage {

surface::TriangleMesh extract_region(const config::SceneConfig& config, const surface::Box& box) {
  const surface::Box whole = surface::clip_box(config.shell);
  const surface::Box cut{box.lo.cwiseMax(whole.lo), box.hi.cwiseMin(whole.hi)};
  char text[160];
  std::snprintf(text, sizeof text, "the box %.4g,%.4g,%.4g,%.4g,%.4g,%.4g mm", 1e3 * box.lo[0], 1e3 * box.lo[1],
                1e3 * box.lo[2], 1e3 * box.hi[0], 1e3 * box.hi[1], 1e3 * box.hi[2]);
  if (!((cut.hi.array() > cut.lo.array()).all()))
    throw Error(std::string(text) + " does not overlap the part's box (allowed: a box that overlaps it)");
  surface::TriangleMesh mesh = config.shell.part
                                   ? surface::clip_to_box(config.shell.part->mesh, cut)
                                   : surface::mesh_shell(surface::make_shell(config.shell), cut,
                                                         surface::default_mesh_options(config.shell.thickness));
  if (mesh.triangles.empty())
    throw Error(std::string(text) + " holds none of the part's solid (allowed: a box that cuts the solid)");
  surface::check_part_mesh(mesh, "the region cut to " + std::string(text));
  return mesh;
}

}  // namespace tpms::drainage
