#include "liggghts/import.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <optional>

#include "common/error.hpp"
#include "common/units.hpp"
#include "packing/bed_contacts.hpp"

namespace tpms::liggghts {

// A data file becomes a packing::Scene: the scene's names are used throughout.
using namespace packing;
using namespace config;
namespace {

bool agree(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

std::string mm(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g mm", 1e3 * v);
  return buf;
}


std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// A hint when a file value is 1000 or 10^6 times what was expected: the other units.
std::string units_hint(double file_value, double expected, liggghts::LammpsUnits units) {
  const double ratio = file_value / expected;
  for (double factor : {1e-3, 1e3, 1e-6, 1e6})
    if (std::abs(ratio / factor - 1.0) < 0.05)
      return units == liggghts::LammpsUnits::Si
                 ? " (is the file in LIGGGHTS units micro? then import it with --units micro)"
                 : " (is the file in SI units? then import it with --units si)";
  return "";
}

}  // namespace

SceneConfig study_config(double cell_size, double diameter) {
  SceneConfig c;  // the paper's material, bed and run settings (PHYSICS.md §1)
  c.shell.type = surface::TpmsType::SchwarzP;
  c.shell.cell_size = cell_size;
  c.shell.thickness = 4.0 * diameter;
  c.shell.kind = surface::ShellKind::LevelSet;
  c.shell.calibration.reset();
  c.shell.cells = {1, 1, 1};
  c.kept_side = surface::Region::SideA;
  c.diameter = diameter;
  c.material = dem::paper_material();
  c.run = RunSettings{};
  c.run.time_step = 1e-6;
  const double time_scale = std::sqrt(2.0 * cell_size / 9.81);  // √(2L/g), as evacuation/scales
  c.run.output_every = std::max<std::int64_t>(1, std::llround(0.165 * time_scale / c.run.time_step));
  c.run.steps = 50 * c.run.output_every;
  return c;
}

ImportedScene import_liggghts(const std::filesystem::path& file, const LiggghtsImportOptions& o,
                              const std::string& provenance) {
  LammpsReadOptions read;
  read.units = o.units;
  read.frozen_types = o.frozen_types;
  read.mobile_types = o.mobile_types;
  ImportedScene out;
  out.data = liggghts::read_lammps_data(file, read);
  const liggghts::LammpsData& d = out.data;
  const std::string where = "data file '" + file.string() + "'";
  const auto at_line = [&](int line) { return where + " line " + std::to_string(line) + ": "; };

  // The trapped spheres' diameters: one (PHYSICS.md §1) or several, a size distribution
  // (§5.1); the wall spheres keep theirs.
  std::vector<double> sizes;    // the distinct mobile diameters, increasing
  std::vector<double> volumes;  // the mobile spheres' solid volume at each
  std::size_t first = d.particles.size();
  for (std::size_t i = 0; i < d.particles.size(); ++i) {
    if (d.particles[i].frozen) continue;
    if (first == d.particles.size()) first = i;
    sizes.push_back(2.0 * d.particles[i].radius);
  }
  if (first == d.particles.size())
    throw Error(where +
                ": no atom is of a mobile type, so nothing would be trapped (check the frozen and mobile types)");
  std::sort(sizes.begin(), sizes.end());
  sizes.erase(std::unique(sizes.begin(), sizes.end(), agree), sizes.end());
  const auto size_index = [&](double diameter) {
    const auto at = std::lower_bound(sizes.begin(), sizes.end(), diameter * (1.0 - 1e-9));
    return static_cast<std::size_t>(at - sizes.begin());
  };
  volumes.assign(sizes.size(), 0.0);
  for (const dem::ParticleInit& p : d.particles)
    if (!p.frozen) volumes[size_index(2.0 * p.radius)] += std::pow(p.radius, 3);
  const double total_volume = std::accumulate(volumes.begin(), volumes.end(), 0.0);
  for (double& v : volumes) v /= total_volume;
  const bool one_size = sizes.size() == 1;
  // Several sizes without a config: the file's own table, by volume, d_p its volume median.
  const std::optional<SizeDistribution> file_sizes =
      one_size ? std::nullopt : std::optional<SizeDistribution>(SizeDistribution::table(sizes, volumes));
  const double diameter = one_size ? sizes.front() : file_sizes->reference_diameter();
  // The cell: the data file's box.
  const Vec3 size = d.box_hi - d.box_lo;
  const std::string box_text = mm(size.x()) + " x " + mm(size.y()) + " x " + mm(size.z());
  SceneConfig c;
  if (o.config) {
    c = *o.config;
    const std::array<int, 3>& n = c.shell.cells;
    const Vec3 cells = surface::clip_box(c.shell).size();
    const std::string config_box =
        c.shell.part ? "the config's part's box is "
                     : "the config's cells (" + surface::cells_text(n) + " of " + mm(c.shell.cell_size) + ") are ";
    for (int a = 0; a < 3; ++a)
      if (!agree(size[a], cells[a]))
        throw Error(where + ": the box is " + box_text + ", but " + config_box + mm(cells.x()) + " x " + mm(cells.y()) +
                    " x " + mm(cells.z()) + ": the config's box must be the data file's" +
                    units_hint(size[a], cells[a], o.units));
    if (one_size && !c.sizes && !agree(c.diameter, diameter))
      throw Error(at_line(d.line[first]) + "the mobile spheres' diameter " + um_text(diameter) +
                  " differs from the config's bed diameter " + um_text(c.diameter) +
                  units_hint(diameter, c.diameter, o.units));
    if (!one_size && !c.sizes) {
      std::size_t other = first;
      while (d.particles[other].frozen || agree(d.particles[other].radius, d.particles[first].radius)) ++other;
      throw Error(at_line(d.line[other]) + "diameter " + um_text(2.0 * d.particles[other].radius) + " differs from " +
                  um_text(2.0 * d.particles[first].radius) + " on line " + std::to_string(d.line[first]) +
                  ": the mobile "
                  "spheres have " +
                  std::to_string(sizes.size()) +
                  " diameters, but the config's bed has one (give a "
                  "config whose [bed] has the size distribution, or none)");
    }
    if (c.sizes) {
      const double lo = c.sizes->d_min(), hi = c.sizes->d_max();
      for (std::size_t i = 0; i < d.particles.size(); ++i) {
        const double di = 2.0 * d.particles[i].radius;
        if (!d.particles[i].frozen && !(di >= lo * (1.0 - 1e-9) && di <= hi * (1.0 + 1e-9)))
          throw Error(at_line(d.line[i]) + "diameter " + um_text(di) + " is outside the config's size distribution (" +
                      um_text(lo) + " to " + um_text(hi) + ")" + units_hint(di, c.diameter, o.units));
      }
    }
  } else {
    if (!agree(size.x(), size.y()) || !agree(size.x(), size.z()))
      throw Error(where + ": the box is " + box_text +
                  ", not a cube: with the study's defaults the cell is the data file's box, one cubic cell (for an "
                  "array of cells give a scene config whose [cell] cells match the box)");
    c = study_config(size.x(), diameter);
    c.sizes = file_sizes;
  }
  if (!agree(d.density, c.material.density))
    throw Error(at_line(d.line.front()) + "density " + number(d.density) + " kg/m^3 differs from the material's " +
                number(c.material.density) + " kg/m^3" +
                (o.config ? std::string(" (the config's [material] density)")
                          : std::string(" (the study's, docs/PHYSICS.md §1)")) +
                units_hint(d.density, c.material.density, o.units));
  if (c.poured_packing)
    throw Error(
        "bed.packing_fraction = \"poured\" packs a bed; an imported bed is the data file's (allowed: a "
        "number in the config given to import)");
  try {
    validate(c);
  } catch (const Error& e) {
    if (o.config) throw;
    throw Error(where + ": the study's defaults do not fit this file (give a scene config): " + e.what());
  }

  // The box moves onto the scene's cell array, whose first cell is [-a, a]^3.
  const surface::Box cube = surface::clip_box(c.shell);
  const Vec3 shift = cube.lo - d.box_lo;
  const auto moved = [&](const Vec3& x) {  // inside the file's box, so inside the cube but for rounding
    const Vec3 y = x + shift;
    return Vec3(std::clamp(y.x(), cube.lo.x(), cube.hi.x()), std::clamp(y.y(), cube.lo.y(), cube.hi.y()),
                std::clamp(y.z(), cube.lo.z(), cube.hi.z()));
  };

  Scene& s = out.scene;
  s.config = c;
  if (!c.shell.part && c.shell.kind == surface::ShellKind::LevelSet) {
    const surface::Shell shell = surface::make_shell(c.shell);
    s.c2 = shell.c2(), s.c3 = shell.c3();
  }
  bool moving = false;
  for (const dem::ParticleInit& p : d.particles) {
    const bool has_velocity = p.v != Vec3::Zero() || p.omega != Vec3::Zero();
    if (p.frozen) out.frozen_with_velocity += has_velocity;
    else moving = moving || has_velocity;
  }
  for (bool wall : {false, true})
    for (const dem::ParticleInit& p : d.particles) {
      if (p.frozen != wall) continue;
      s.id.push_back(p.id);
      s.x.push_back(moved(p.x));
      s.radius.push_back(p.radius);
      s.role.push_back(wall ? Role::Wall : Role::Trapped);
      if (moving) {
        s.v.push_back(wall ? Vec3::Zero() : p.v);
        s.omega.push_back(wall ? Vec3::Zero() : p.omega);
      }
      ++(wall ? s.counts.wall : s.counts.trapped);
    }

  double volume = 0.0;
  for (double r : s.radius) volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  s.bed.count = s.x.size();
  s.bed.packing_fraction = volume / (size.x() * size.y() * size.z());  // of the imported spheres, in the box
  s.bed.set(bed_contacts(s.x, s.radius, cube, {false, false, false}, c.diameter));
  s.provenance = provenance + "; imported from LIGGGHTS data file '" + std::filesystem::absolute(file).string() +
                 "' (units " + liggghts::lammps_units_name(o.units) + "): " + d.title;
  return out;
}

}  // namespace tpms::liggghts
