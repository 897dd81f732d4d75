#include "packing/scene.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/error.hpp"
#include "common/hdf5_file.hpp"
#include "common/output_file.hpp"
#include "packing/law_relax.hpp"
#include "surface/part_solid.hpp"

namespace tpms::packing {
namespace {
constexpr const char* kFormat = "tpms-evacuation scene 1";
}

surface::Shell stored_shell(const config::SceneConfig& config, double c2, double c3) {
  if (config.shell.kind != surface::ShellKind::LevelSet) return surface::make_shell(config.shell);
  return surface::Shell::level_set(surface::Tpms(config.shell.type, config.shell.cell_size), c2, c3,
                                   config.shell.thickness);
}

std::shared_ptr<const surface::Regions> stored_regions(const config::SceneConfig& config, double c2, double c3) {
  if (!config.shell.part) return std::make_shared<const surface::Shell>(stored_shell(config, c2, c3));
  return std::make_shared<const surface::PartSolid>(*config.shell.part, config.shell.thickness,
                                                    wall_reach(config.largest_diameter()), config.run.voxel);
}

Scene make_scene(const config::SceneConfig& config, const std::string& provenance,
                 const std::function<void(const std::string&, double)>& progress) {
  validate(config);
  if (config.poured_packing)
    throw Error("bed.packing_fraction = \"poured\" is measured before a bed is packed (PHYSICS.md §10)");
  const surface::Box box = surface::clip_box(config.shell);
  const bool settles = config.relax == config::BedRelax::Gravity;
  BedOptions o;
  o.box = settles ? settling_box(box, config.protocol.up, config.largest_diameter(), config.packing_fraction) : box;
  config::check_bed_size(config, o.box.volume());  // the box the bed is packed in
  const bool part = config.shell.part != nullptr;
  std::optional<surface::Shell> shell;
  if (!part) shell = surface::make_shell(config.shell);
  o.diameter = config.diameter;
  o.sizes = config.sizes;
  o.packing_fraction = config.packing_fraction;
  o.max_overlap = config.max_overlap;
  o.seed = config.seed;
  Bed bed = pack_random_bed(o, [&](int, double deepest) {
    // Overlaps fall roughly geometrically from ~0.5 d_p to the target.
    if (progress)
      progress("packing", std::clamp(std::log(0.5 / deepest) / std::log(0.5 / (0.9 * o.max_overlap)), 0.0, 1.0));
  });
  LawRelaxed relaxed;  // the contact law's relaxation, when the config asks for it
  if (config.relax == config::BedRelax::ContactLaw) {
    relaxed = relax_with_contact_law(bed, box, config, [&](double f) {
      if (progress) progress("relaxing with the contact law", f);
    });
    bed.centres = relaxed.centres;
    std::vector<double> radius(bed.diameters.size());
    for (std::size_t i = 0; i < radius.size(); ++i) radius[i] = 0.5 * bed.diameters[i];
    bed.stats.set(bed_contacts(bed.centres, radius, box, {true, true, true}, config.diameter));
    bed.stats.relax_steps = relaxed.steps;
  }
  if (settles) {
    const dem::Simulation settled = settle_under_gravity(bed, o.box, config, [&](double f) {
      if (progress) progress("settling under gravity", f);
    });
    bed = settled_bed(settled, bed, box, config.protocol.up);
  }
  if (progress) progress("carving", 0.0);
  const std::shared_ptr<const surface::Regions> regions =
      part ? stored_regions(config, 0.0, 0.0) : std::make_shared<const surface::Shell>(*shell);
  const CarvedBed carved =
      carve(bed.centres, bed.largest_diameter, *regions, config.kept_side, config.keep_unreachable_wall);
  Scene s;
  s.config = config;
  if (shell && shell->kind() == surface::ShellKind::LevelSet) s.c2 = shell->c2(), s.c3 = shell->c3();
  s.id = carved.ids;
  s.x = carved.centres;
  s.radius.reserve(s.x.size());
  for (const std::int64_t id : s.id) s.radius.push_back(0.5 * bed.diameters[id - 1]);
  s.role = carved.roles;
  if (config.relax_time > 0.0) {  // the relaxation's velocities, kept (PHYSICS.md §5.1)
    for (const std::int64_t id : s.id) {
      s.v.push_back(relaxed.v[id - 1]);
      s.omega.push_back(relaxed.omega[id - 1]);
    }
  }
  s.bed = bed.stats;
  s.counts = carved.counts;
  s.provenance = provenance;
  if (progress) progress("carving", 1.0);
  return s;
}

void write_scene(const std::filesystem::path& path, const Scene& s) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    Hdf5File f = Hdf5File::create(tmp);
    f.set("format", std::string(kFormat));
    f.set("config_toml", config::to_toml(s.config));
    f.set("provenance", s.provenance);
    f.set("c2", s.c2);
    f.set("c3", s.c3);
    f.set("kept_side", config::side_name(s.config.kept_side));
    f.set("bed_packing_fraction", s.bed.packing_fraction);
    f.set("bed_deepest_overlap_over_d", s.bed.deepest_overlap);
    f.set("bed_mean_coordination", s.bed.mean_coordination);
    f.set("bed_contacts_per_sphere", s.bed.contacts_per_sphere);
    f.set("bed_mean_overlap_over_d", s.bed.mean_overlap);
    f.set("bed_relax_steps", s.bed.relax_steps);
    f.set("bed_count", static_cast<std::int64_t>(s.bed.count));
    f.set("bed_iterations", static_cast<std::int64_t>(s.bed.iterations));
    f.set("bed_seconds", s.bed.seconds);
    f.set("count_trapped", static_cast<std::int64_t>(s.counts.trapped));
    f.set("count_wall", static_cast<std::int64_t>(s.counts.wall));
    f.set("count_wall_dropped", static_cast<std::int64_t>(s.counts.wall_dropped));
    f.set("count_deleted", static_cast<std::int64_t>(s.counts.deleted));
    f.write("particles/id", s.id);
    f.write("particles/x", s.x);
    f.write("particles/radius", s.radius);
    std::vector<std::uint8_t> role(s.role.size());
    for (std::size_t i = 0; i < role.size(); ++i) role[i] = static_cast<std::uint8_t>(s.role[i]);
    f.write("particles/role", role);
    if (!s.v.empty()) {
      f.write("particles/v", s.v);
      f.write("particles/omega", s.omega);
    }
  });
}

namespace {
Hdf5File open_scene(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error("scene file '" + path.string() + "' does not exist");
  Hdf5File f = [&] {
    try {
      return Hdf5File::open(path);
    } catch (const Error&) {
      throw Error("'" + path.string() + "' is not a scene file (not HDF5)");
    }
  }();
  if (!f.has_attribute("format") || f.get_string("format") != kFormat)
    throw Error("'" + path.string() + "' is not a scene file (no '" + kFormat + "' format tag)");
  return f;
}

config::SceneConfig scene_config_of(const Hdf5File& f, const std::filesystem::path& path) {
  return config::parse_scene_config(f.get_string("config_toml"), path.string() + " (config)", path.parent_path());
}
}  // namespace

config::SceneConfig scene_file_config(const std::filesystem::path& path) {
  return scene_config_of(open_scene(path), path);
}

Scene read_scene(const std::filesystem::path& path) {
  Hdf5File f = open_scene(path);
  Scene s;
  s.config = scene_config_of(f, path);
  s.provenance = f.get_string("provenance");
  s.c2 = f.get_double("c2");
  s.c3 = f.get_double("c3");
  s.bed.packing_fraction = f.get_double("bed_packing_fraction");
  s.bed.deepest_overlap = f.get_double("bed_deepest_overlap_over_d");
  s.bed.mean_coordination = f.get_double("bed_mean_coordination");
  // Scenes packed before these were recorded have NaN contacts and no contact-law relaxation.
  const auto optional = [&](const char* name) { return f.has_attribute(name) ? f.get_double(name) : std::nan(""); };
  s.bed.contacts_per_sphere = optional("bed_contacts_per_sphere");
  s.bed.mean_overlap = optional("bed_mean_overlap_over_d");
  s.bed.relax_steps = f.has_attribute("bed_relax_steps") ? f.get_int("bed_relax_steps") : 0;
  s.bed.count = static_cast<std::size_t>(f.get_int("bed_count"));
  s.bed.iterations = static_cast<int>(f.get_int("bed_iterations"));
  s.bed.seconds = f.get_double("bed_seconds");
  s.counts.trapped = static_cast<std::size_t>(f.get_int("count_trapped"));
  s.counts.wall = static_cast<std::size_t>(f.get_int("count_wall"));
  s.counts.wall_dropped = static_cast<std::size_t>(f.get_int("count_wall_dropped"));
  s.counts.deleted = static_cast<std::size_t>(f.get_int("count_deleted"));
  s.id = f.read_int64("particles/id");
  s.x = f.read_vec3("particles/x");
  s.radius = f.read_doubles("particles/radius");
  const std::vector<std::uint8_t> role = f.read_uint8("particles/role");
  const std::size_t n = s.id.size();
  if (s.x.size() != n || s.radius.size() != n || role.size() != n || n != s.counts.trapped + s.counts.wall)
    throw Error("'" + path.string() + "' is not a consistent scene file (particle arrays and counts differ)");
  if (f.has_dataset("particles/v")) {
    s.v = f.read_vec3("particles/v");
    s.omega = f.read_vec3("particles/omega");
    if (s.v.size() != n || s.omega.size() != n)
      throw Error("'" + path.string() + "' is not a consistent scene file (velocity and particle arrays differ)");
  }
  s.role.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (role[i] > 1) throw Error("'" + path.string() + "': particle role " + std::to_string(role[i]) + " is unknown");
    s.role[i] = static_cast<Role>(role[i]);
    if ((i < s.counts.trapped) != (s.role[i] == Role::Trapped))
      throw Error("'" + path.string() + "': trapped particles must come first");
  }
  return s;
}

}  // namespace tpms::packing
