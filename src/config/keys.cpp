#include "config/keys.hpp"

#include <cmath>
#include <sstream>

#include "common/number_text.hpp"
#include "common/units.hpp"
#include "config/write_groups.hpp"

// Each entry of the table names only what differs from Key's defaults; GCC 12 warns about the
// members a designated initializer leaves to their defaults, which is the point here.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace tpms::config {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string Range::text() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string s;
  if (has_lo) s += std::string(lo_open ? "> " : ">= ") + exact(lo);
  if (has_lo && has_hi) s += " and ";
  if (has_hi) s += std::string(hi_open ? "< " : "<= ") + exact(hi);
  return s.empty() ? "a finite number" : s;
}

Range above(double lo) { return Range{lo, Range{}.hi, true, false}; }
Range at_least(double lo) { return Range{lo, Range{}.hi, false, false}; }
Range between(double lo, double hi, bool lo_open, bool hi_open) { return Range{lo, hi, lo_open, hi_open}; }

std::string Key::value_text(const SceneConfig& c) const {
  const std::string u = *unit ? std::string(" ") + unit : std::string();
  if (holds_word(c)) return "\"" + get_text(c) + "\"";
  if (get_number) return exact(get_number(c) / scale) + u;
  if (get_integer) return std::to_string(get_integer(c)) + u;
  if (get_bool) return get_bool(c) ? "true" : "false";
  if (get_text) return "\"" + get_text(c) + "\"";
  return "";
}

// The accessors of a plain key, from the expression that names its field in a SceneConfig.
#define NUMBER(field)                                                   \
  .get_number = [](const SceneConfig& c) -> double { return c.field; }, \
  .set_number = [](SceneConfig& c, double v) { c.field = v; }
#define INTEGER(field)                                                         \
  .get_integer = [](const SceneConfig& c) -> std::int64_t { return c.field; }, \
  .set_integer = [](SceneConfig& c, std::int64_t v) { c.field = v; }
#define BOOL(field)                                                 \
  .get_bool = [](const SceneConfig& c) -> bool { return c.field; }, \
  .set_bool = [](SceneConfig& c, bool v) { c.field = v; }
// A name from a list: the field's type has name() and parse() functions.
#define NAMED(field, name, parse)                                              \
  .get_text = [](const SceneConfig& c) { return std::string(name(c.field)); }, \
  .set_text = [](SceneConfig& c, const std::string& text, const std::string&) { c.field = parse(text); }
#define DIRECTION(field)                                                             \
  .get_text = [](const SceneConfig& c) { return direction_text(c.field); },          \
  .set_text = [](SceneConfig& c, const std::string& text, const std::string& what) { \
    c.field = parse_direction(text, what);                                           \
  }

namespace {

bool vibrates(const SceneConfig& c) { return c.protocol.vibrates(); }
bool rotates(const SceneConfig& c) { return c.protocol.rotates(); }
bool is_part(const SceneConfig& c) { return c.shell.part != nullptr; }
bool is_tpms(const SceneConfig& c) { return c.shell.part == nullptr; }
bool is_periodic(const SceneConfig& c) { return any_periodic(c.shell.periodic); }
bool is_mixed(const SceneConfig& c) { return c.run.precision == dem::Precision::Mixed; }
bool relaxes_with_law(const SceneConfig& c) { return c.relax != BedRelax::Fire; }
bool has_relax_time(const SceneConfig& c) { return c.relax_time > 0.0; }
std::string nothing(const SceneConfig&) { return ""; }  // written with the first key of its group

const char* const kSizeGroup = "one of: diameter; d10, d50, d90 (with d_min, d_max); sizes with fractions";

// One entry a key, as it reads best: the table is kept out of clang-format.
// clang-format off
std::vector<Key> make_keys() {
  const Range finite{};
  return {
      // [cell]: a TPMS cell (type, shell, cells, periodic) or a user's part (stl, stl_fingerprint).
      {.table = "cell", .name = "stl", .kind = Kind::Text,
       .help = "a part (binary or ASCII STL, mm) instead of a TPMS type: its solid is the wall",
       .written = is_part, .write = write_part_keys},
      {.table = "cell", .name = "stl_fingerprint", .kind = Kind::Text,
       .help = "the part's fingerprint, written with a scene: a stored config checks its STL by it",
       .written = is_part, .write = nothing},
      {.table = "cell", .name = "type", .kind = Kind::Text, .required = true,
       .help = "schwarz_p (p), gyroid, diamond, iwp, frd, i2y",
       .by_group = true, NAMED(shell.type, surface::type_name, surface::parse_type), .written = is_tpms},
      {.table = "cell", .name = "size", .kind = Kind::Length, .unit = "m", .required = true,
       .help = "cell edge L (a part: its box's longest edge, the default)", .by_group = true,
       NUMBER(shell.cell_size)},
      {.table = "cell", .name = "thickness", .kind = Kind::Length, .unit = "m", .required = true,
       .help = "shell (wall) thickness t", NUMBER(shell.thickness)},
      {.table = "cell", .name = "shell", .kind = Kind::Text, .required = true,
       .help = "levelset (the study's band between two level sets) or distance (uniformly thick)",
       .by_group = true, NAMED(shell.kind, surface::shell_kind_name, surface::parse_shell_kind), .written = is_tpms},
      {.table = "cell", .name = "cells", .kind = Kind::Text, .option = "cells",
       .help = "array of cells NxMxK, e.g. 2x2x2", .by_group = true,
       .get_text = [](const SceneConfig& c) { return surface::cells_text(c.shell.cells); },
       .set_text = [](SceneConfig& c, const std::string& text, const std::string&) {
         c.shell.cells = surface::parse_cells(text);
       },
       .written = is_tpms},
      {.table = "cell", .name = "periodic", .kind = Kind::Text, .option = "periodic",
       .help = "periodic axes of the array's box, any of x, y, z (e.g. xy): powder leaves only through the other faces",
       .get_text = [](const SceneConfig& c) { return periodic_text(c.shell.periodic); },
       .set_text = [](SceneConfig& c, const std::string& text, const std::string&) {
         c.shell.periodic = surface::parse_periodic(text);
       },
       .written = is_periodic},

      // [bed]: the spheres' size, one of three ways (bed.diameter writes the group).
      {.table = "bed", .name = "diameter", .kind = Kind::Length, .unit = "m", .help = kSizeGroup,
       .write = write_bed_sizes},
      {.table = "bed", .name = "d10", .kind = Kind::Length, .unit = "m",
       .help = "a log-normal by volume through D10, D50, D90", .write = nothing},
      {.table = "bed", .name = "d50", .kind = Kind::Length, .unit = "m", .help = "see d10", .write = nothing},
      {.table = "bed", .name = "d90", .kind = Kind::Length, .unit = "m", .help = "see d10", .write = nothing},
      {.table = "bed", .name = "d_min", .kind = Kind::Length, .unit = "m",
       .help = "the log-normal's truncation below (default its D1)", .write = nothing},
      {.table = "bed", .name = "d_max", .kind = Kind::Length, .unit = "m",
       .help = "the log-normal's truncation above (default its D99)", .write = nothing},
      {.table = "bed", .name = "sizes", .kind = Kind::Lengths, .unit = "m",
       .help = "a table of diameters (with fractions)", .write = nothing},
      {.table = "bed", .name = "fractions", .kind = Kind::Numbers,
       .help = "the volume fraction of each of sizes, summing to 1", .write = nothing},
      {.table = "bed", .name = "packing_fraction", .kind = Kind::NumberOrWord, .required = true,
       .help = "solid volume fraction phi of the bed, or \"poured\": the poured test's phi of this powder",
       .has_range = true, .range = between(0.0, 0.63, true, false), .word = "poured",
       .get_number = [](const SceneConfig& c) -> double { return c.packing_fraction; },
       .set_number = [](SceneConfig& c, double v) { c.packing_fraction = v, c.poured_packing = false; },
       .get_text = [](const SceneConfig& c) { return std::string(c.poured_packing ? "poured" : ""); },
       .set_text = [](SceneConfig& c, const std::string&, const std::string&) { c.poured_packing = true; }},
      {.table = "bed", .name = "seed", .kind = Kind::Integer, .required = true, .option = "seed",
       .help = "random seed of the bed", .has_range = true, .range = at_least(0.0),
       .get_integer = [](const SceneConfig& c) { return static_cast<std::int64_t>(c.seed); },
       .set_integer = [](SceneConfig& c, std::int64_t v) { c.seed = static_cast<std::uint64_t>(v); }},
      {.table = "bed", .name = "max_overlap", .kind = Kind::Number,
       .help = "deepest overlap the relaxation leaves, a fraction of the smaller diameter", .has_range = true,
       .range = between(0.0, 0.5, true, true), NUMBER(max_overlap)},
      {.table = "bed", .name = "relax", .kind = Kind::Text,
       .help = "fire (default), contact_law (after FIRE, the bed run with [material]'s contact law, cohesion "
               "included, periodic and without gravity, to rest) or gravity (packed taller, settled under gravity "
               "with that law on a floor, cut to the box) (PHYSICS.md 5.1)",
       NAMED(relax, bed_relax_name, parse_bed_relax), .written = relaxes_with_law},
      {.table = "bed", .name = "relax_time", .kind = Kind::Number, .unit = "s",
       .help = "with relax = contact_law: stop its run after this time and keep its velocities (default: to rest)",
       .has_range = true, .range = above(0.0), .always = false, NUMBER(relax_time), .written = has_relax_time},
      {.table = "bed", .name = "kept_side", .kind = Kind::Text,
       .help = "A (f < 0, below the band) or B (f > 0): the side whose powder is trapped",
       NAMED(kept_side, side_name, parse_side)},
      {.table = "bed", .name = "keep_unreachable_wall", .kind = Kind::Bool,
       .help = "keep wall spheres no trapped sphere can reach (cost study)", BOOL(keep_unreachable_wall)},

      // [material]: checked by dem::validate(Material).
      {.table = "material", .name = "youngs_modulus", .kind = Kind::Number, .unit = "Pa", .required = true,
       .help = "Young's modulus E", NUMBER(material.youngs_modulus)},
      {.table = "material", .name = "poisson_ratio", .kind = Kind::Number, .required = true,
       .help = "Poisson's ratio", NUMBER(material.poisson_ratio)},
      {.table = "material", .name = "density", .kind = Kind::Number, .unit = "kg/m^3", .required = true,
       .help = "particle density", NUMBER(material.density)},
      {.table = "material", .name = "friction", .kind = Kind::Number, .required = true,
       .help = "sliding friction coefficient", NUMBER(material.friction)},
      {.table = "material", .name = "rolling_friction", .kind = Kind::Number, .required = true,
       .help = "rolling friction coefficient (CDT)", NUMBER(material.rolling_friction)},
      {.table = "material", .name = "restitution", .kind = Kind::Number, .required = true,
       .help = "coefficient of restitution", NUMBER(material.restitution)},
      {.table = "material", .name = "cohesion_kJ_per_m3", .kind = Kind::Number, .unit = "kJ/m^3",
       .required = true, .option = "kc", .help = "cohesion energy density k_c (kJ/m^3), e.g. 35", .scale = 1e3,
       NUMBER(material.cohesion_energy_density)},
      {.table = "material", .name = "coulomb_cap", .kind = Kind::Text, .option = "coulomb-cap",
       .help = "what the friction cap mu|F_n| takes as F_n with cohesion: repulsive (Hertz + damping, "
               "LIGGGHTS 3.4-3.8 default) or net (also the SJKR force, LIGGGHTS <= 3.3.1)",
       NAMED(material.coulomb_cap, dem::coulomb_cap_name, dem::parse_coulomb_cap)},

      // [run]
      {.table = "run", .name = "time_step", .kind = Kind::Number, .unit = "s", .required = true,
       .help = "time step", .has_range = true, .range = above(0.0), NUMBER(run.time_step)},
      {.table = "run", .name = "steps", .kind = Kind::Integer, .required = true, .option = "steps",
       .help = "steps to run", .has_range = true, .range = at_least(1.0), INTEGER(run.steps)},
      {.table = "run", .name = "output_every", .kind = Kind::Integer, .required = true, .option = "output-every",
       .help = "steps between outputs", .has_range = true, .range = at_least(1.0), INTEGER(run.output_every)},
      {.table = "run", .name = "wall", .kind = Kind::Text, .required = true, .option = "wall",
       .help = "particles (frozen wall particles) or sdf (the meshed shell)",
       NAMED(run.wall, wall_kind_name, parse_wall_kind)},
      {.table = "run", .name = "voxel", .kind = Kind::Length, .unit = "m",
       .help = "SDF grid voxel (wall sdf), at most the shell thickness", .has_range = true, .range = above(0.0),
       NUMBER(run.voxel)},
      {.table = "run", .name = "skin", .kind = Kind::Length, .unit = "m",
       .help = "neighbour-list skin, at most d_p", .has_range = true, .range = above(0.0), NUMBER(run.skin)},
      {.table = "run", .name = "checkpoint_every", .kind = Kind::Number, .unit = "s", .option = "checkpoint-every",
       .help = "wall-clock seconds between checkpoints", .has_range = true, .range = above(0.0),
       NUMBER(run.checkpoint_every)},
      {.table = "run", .name = "stop_at_rest", .kind = Kind::Bool, .option = "stop-at-rest",
       .help = "true (default) or false: end the run once no sphere has left for t* 0.5 and the kinetic "
               "energy stays below 1e-4 of its peak",
       BOOL(run.stop_at_rest)},
      {.table = "run", .name = "always_cohesion_kernel", .kind = Kind::Bool,
       .help = "the SJKR kernel even when k_c = 0 (cost study; results unchanged)", BOOL(run.switches.cohesion)},
      {.table = "run", .name = "always_rolling_kernel", .kind = Kind::Bool,
       .help = "the CDT kernel even when mu_r = 0 (cost study; results unchanged)", BOOL(run.switches.rolling)},
      {.table = "run", .name = "list_frozen_pairs", .kind = Kind::Bool,
       .help = "list and evaluate frozen-frozen pairs, as LIGGGHTS does (cost study; results unchanged)",
       BOOL(run.switches.frozen_pairs)},
      {.table = "run", .name = "reorder_every", .kind = Kind::Integer,
       .help = "neighbour rebuilds between spatial re-sorts of the storage (0: never; results change in their last bits)",
       .has_range = true, .range = between(0.0, 1e6, false, false), INTEGER(run.reorder_every)},
      {.table = "run", .name = "precision", .kind = Kind::Text, .option = "precision",
       .help = "double (default) or mixed: each sphere-sphere contact's law in float on twice the lanes; its "
               "geometry, the walls, the force sums and the integration in double (docs/DESIGN.md \"Precision\")",
       NAMED(run.precision, dem::precision_name, dem::parse_precision), .written = is_mixed},
      {.table = "run", .name = "realizations", .kind = Kind::Integer, .option = "realizations",
       .help = "runs of the scene that differ only by a time step 1e-7 apart, for a band on every "
               "answer (PHYSICS.md §11)",
       .has_range = true, .range = between(1.0, 256.0, false, false), INTEGER(run.realizations)},

      // [protocol] (PHYSICS.md §7): the vibration keys as given, written resolved for the run.
      {.table = "protocol", .name = "up", .kind = Kind::Direction, .option = "up",
       .help = "the part's direction that points up, e.g. [111] or [0,1,1] (default [001])", DIRECTION(protocol.up)},
      {.table = "protocol", .name = "vibration_peak_acceleration", .kind = Kind::Number, .unit = "g",
       .option = "vibration-peak-acceleration", .help = "vibration peak acceleration in g (instead of the amplitude)",
       .replaces = "vibration_amplitude",
       NUMBER(protocol.peak_acceleration), .write = write_peak_acceleration_note},
      {.table = "protocol", .name = "vibration_frequency", .kind = Kind::Number, .unit = "Hz",
       .option = "vibration-frequency", .help = "vibrate the part at this frequency (Hz)", .has_range = true,
       .range = above(0.0), .always = false, NUMBER(protocol.frequency), .written = vibrates},
      {.table = "protocol", .name = "vibration_amplitude", .kind = Kind::Length, .unit = "m",
       .option = "vibration-amplitude", .help = "vibration amplitude, e.g. 50um", .replaces = "vibration_peak_acceleration",
       .get_number = [](const SceneConfig& c) { return resolved_vibration(c).amplitude; },
       .set_number = [](SceneConfig& c, double v) { c.protocol.amplitude = v; }, .written = vibrates},
      {.table = "protocol", .name = "vibration_direction", .kind = Kind::Direction,
       .option = "vibration-direction", .help = "vibration direction, e.g. [001] (default: up)",
       .get_text = [](const SceneConfig& c) { return direction_text(resolved_vibration(c).direction); },
       .set_text = [](SceneConfig& c, const std::string& text, const std::string& what) {
         c.protocol.direction = parse_direction(text, what);
       },
       .written = vibrates},
      {.table = "protocol", .name = "vibration_start", .kind = Kind::Number, .unit = "s",
       .option = "vibration-start", .help = "vibration start (s, default 0)", .has_range = true,
       .range = at_least(0.0), .always = false, NUMBER(protocol.start), .written = vibrates},
      {.table = "protocol", .name = "vibration_stop", .kind = Kind::Number, .unit = "s",
       .option = "vibration-stop", .help = "vibration stop (s, default the run's end)", .has_range = true,
       .range = above(0.0), .always = false,
       .get_number = [](const SceneConfig& c) { return resolved_vibration(c).stop; },
       .set_number = [](SceneConfig& c, double v) { c.protocol.stop = v; }, .written = vibrates},
      {.table = "protocol", .name = "vibration_sweep_to", .kind = Kind::Number, .unit = "Hz",
       .option = "vibration-sweep-to", .help = "sweep the frequency linearly to this value (Hz) at the stop",
       .has_range = true, .range = above(0.0), .always = false,
       .get_number = [](const SceneConfig& c) { return resolved_vibration(c).sweep_to; },
       .set_number = [](SceneConfig& c, double v) { c.protocol.sweep_to = v; }, .written = vibrates},
      {.table = "protocol", .name = "rotation_rate", .kind = Kind::Number, .unit = "rpm", .option = "rotation-rate",
       .help = "spin the part at this rate (rpm) about --rotation-axis", .has_range = true, .range = finite,
       NUMBER(protocol.rotation_rate), .written = rotates},
      {.table = "protocol", .name = "rotation_axis", .kind = Kind::Direction, .option = "rotation-axis",
       .help = "the spin axis, fixed in the part, e.g. [001] (default: up)",
       .get_text = [](const SceneConfig& c) { return direction_text(c.protocol.rotation_axis.value_or(c.protocol.up)); },
       .set_text = [](SceneConfig& c, const std::string& text, const std::string& what) {
         c.protocol.rotation_axis = parse_direction(text, what);
       },
       .written = rotates},
      {.table = "protocol", .name = "tilt_axis", .kind = Kind::Direction, .option = "tilt-axis",
       .help = "the tilt axis, fixed in the station, e.g. [100] (default [100])", DIRECTION(protocol.tilt_axis),
       .written = rotates},
      {.table = "protocol", .name = "tilt", .kind = Kind::Tilt, .option = "tilt",
       .help = "tilt schedule \"time:degrees,...\" (s, degrees), smooth ramps between keys, e.g. "
               "\"0.02:90,0.06:90,0.08:0\"",
       .get_text = [](const SceneConfig& c) { return tilt_text(c.protocol.tilt); },
       .set_text = [](SceneConfig& c, const std::string& text, const std::string& what) {
         c.protocol.tilt = parse_tilt(text, what);
       },
       .written = [](const SceneConfig& c) { return rotates(c) && !c.protocol.tilt.empty(); },
       .write = write_tilt},
  };
}
// clang-format on

}  // namespace

const std::vector<const char*>& tables() {
  static const std::vector<const char*> names = {"cell", "bed", "material", "run", "protocol"};
  return names;
}

const std::vector<Key>& keys() {
  static const std::vector<Key> table = make_keys();
  return table;
}

const Key* find_key(const std::string& path) {
  for (const Key& k : keys())
    if (k.path() == path) return &k;
  return nullptr;
}

}  // namespace tpms::config
