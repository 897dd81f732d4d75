#include "evacuation/evacuation_setup.hpp"

#include "dem/sdf_wall.hpp"
#include "surface/shell_mesher.hpp"
#include "surface/shell_sdf.hpp"

namespace tpms::evacuation {

using config::WallKind;
using packing::Role;

std::shared_ptr<const surface::SdfGrid> shell_sdf_grid(const config::SceneConfig& c, double c2, double c3,
                                                       const std::function<void(const std::string&)>& progress) {
  surface::ShellSdfOptions o;
  o.voxel = c.run.voxel;
  if (c.shell.part) {  // the part's own mesh, as checked when it was read
    if (progress) progress("building the SDF grid of the part");
    return std::make_shared<const surface::SdfGrid>(
        surface::SdfGrid::from_mesh(c.shell.part->mesh, o.voxel, o.half_width));
  }
  const surface::Shell shell = packing::stored_shell(c, c2, c3);
  // Along a periodic axis the shell is meshed past the box's faces, farther than the wall's
  // reach: sampled in the box (docs/DESIGN.md "Periodic boundaries"), the wall is then the
  // repeating shell right up to the faces, with no cap where the mesh is clipped.
  surface::Box clip = surface::clip_box(c.shell);
  const double pad = o.half_width + 2.0 * c.largest_diameter();
  for (int d = 0; d < 3; ++d)
    if (c.shell.periodic[d]) clip.lo[d] -= pad, clip.hi[d] += pad;
  if (progress) progress("meshing the shell");
  const surface::TriangleMesh mesh = surface::mesh_shell(shell, clip, surface::default_mesh_options(c.shell.thickness));
  if (progress) progress("building the SDF grid");
  // Shrunk by R, the wall touches a sphere once its centre reaches the mesh (φ_grid < 0):
  // the default band (±30 µm) resolves everything from there to R + skin beyond it.
  return std::make_shared<const surface::SdfGrid>(surface::shell_sdf(mesh, shell, clip, o));
}

std::vector<std::shared_ptr<const dem::WallField>> make_walls(const config::SceneConfig& c, double c2, double c3,
                                                              const std::function<void(const std::string&)>& progress) {
  if (c.run.wall != WallKind::Sdf) return {};
  return {std::make_shared<const dem::SdfWall>(shell_sdf_grid(c, c2, c3, progress), 0.5 * c.largest_diameter(),
                                               surface::describe(c.shell))};
}

dem::SimulationConfig simulation_config(const config::SceneConfig& c, int threads) {
  dem::SimulationConfig config;
  config.material = c.material;
  config.time_step = c.run.time_step;
  config.skin = c.run.skin;
  config.threads = threads;
  config.switches = c.run.switches;
  config.precision = c.run.precision;
  config.reorder_every = static_cast<int>(c.run.reorder_every);
  config.gravity = Vec3::Zero() - dem::kGravity * c.protocol.up;  // 0 − 0: no −0 components
  config.vibration = config::resolved_vibration(c);
  config.rotation = config::resolved_rotation(c);
  const surface::Box cube = surface::clip_box(c.shell);
  config.removal_box = dem::RemovalBox{cube.lo, cube.hi};
  config.periodic = dem::PeriodicBox{c.shell.periodic, cube.lo, cube.hi};
  return config;
}

EvacuationSetup make_evacuation(const packing::Scene& scene, int threads,
                                const std::function<void(const std::string&)>& progress) {
  return make_evacuation(scene, threads, make_walls(scene.config, scene.c2, scene.c3, progress));
}

EvacuationSetup make_evacuation(const packing::Scene& scene, int threads,
                                std::vector<std::shared_ptr<const dem::WallField>> walls) {
  const config::SceneConfig& c = scene.config;
  EvacuationSetup s;
  s.config = simulation_config(c, threads);
  const bool particle_wall = c.run.wall == WallKind::Particles;
  for (std::size_t i = 0; i < scene.x.size(); ++i) {
    const bool wall = scene.role[i] == Role::Wall;
    if (wall && !particle_wall) continue;
    dem::ParticleInit p{scene.id[i], scene.x[i], scene.radius[i], wall};
    if (!scene.v.empty() && !wall) p.v = scene.v[i], p.omega = scene.omega[i];
    s.particles.push_back(p);
  }
  s.walls = std::move(walls);
  if (particle_wall) {
    s.wall_description = std::to_string(scene.counts.wall) + " frozen wall particles";
  } else {
    s.wall_description = s.walls.front()->description();
    auto sampler = s.walls.front()->sampler();
    for (const dem::ParticleInit& p : s.particles) s.sdf_start_contacts += sampler->sample(p.x).distance < p.radius;
  }
  return s;
}

}  // namespace tpms::evacuation
