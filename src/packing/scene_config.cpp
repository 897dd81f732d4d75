#include "packing/scene_config.hpp"

#include <cctype>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "common/units.hpp"
#include "dem/simulation_config.hpp"

namespace tpms::packing {
namespace {

// One table of the config, read key by key; whatever is left unread at the end is unknown.
class Table {
 public:
  Table(const toml::table& root, std::string name, std::string source)
      : name_(std::move(name)), source_(std::move(source)) {
    const toml::node* node = root.get(name_);
    if (!node) fail("missing table [" + name_ + "]");
    if (!node->is_table()) fail("[" + name_ + "] must be a table");
    table_ = node->as_table();
  }

  [[noreturn]] void fail(const std::string& what) const { throw Error(source_ + ": " + what); }
  std::string key(const std::string& k) const { return name_ + "." + k; }

  const toml::node* find(const std::string& k, bool required) {
    seen_.insert(k);
    const toml::node* n = table_ ? table_->get(k) : nullptr;
    if (!n && required) fail("missing key " + key(k));
    return n;
  }

  double number(const std::string& k, bool required, double fallback) {
    const toml::node* n = find(k, required);
    if (!n) return fallback;
    if (auto v = n->value<double>(); v && (n->is_floating_point() || n->is_integer())) return *v;
    fail(key(k) + " must be a number");
  }
  std::int64_t integer(const std::string& k, bool required, std::int64_t fallback) {
    const toml::node* n = find(k, required);
    if (!n) return fallback;
    if (n->is_integer()) return *n->value<std::int64_t>();
    fail(key(k) + " must be an integer");
  }
  bool boolean(const std::string& k, bool fallback) {
    const toml::node* n = find(k, false);
    if (!n) return fallback;
    if (n->is_boolean()) return *n->value<bool>();
    fail(key(k) + " must be true or false");
  }
  std::string text(const std::string& k, bool required, const std::string& fallback) {
    const toml::node* n = find(k, required);
    if (!n) return fallback;
    if (n->is_string()) return *n->value<std::string>();
    fail(key(k) + " must be a string");
  }
  // A string with a unit, or a bare number in millimetres.
  double length(const std::string& k, bool required, double fallback) {
    const toml::node* n = find(k, required);
    if (!n) return fallback;
    try {
      if (n->is_string()) return parse_length(*n->value<std::string>(), key(k));
      if (n->is_floating_point() || n->is_integer()) return *n->value<double>() * 1e-3;
    } catch (const Error& e) {
      fail(e.what());
    }
    fail(key(k) + " must be a length such as \"45um\" or \"1.35mm\"");
  }
  template <class F>
  auto convert(const std::string& k, F parse) {
    try {
      return parse();
    } catch (const Error& e) {
      fail(key(k) + ": " + e.what());
    }
  }

  // A direction: "[hkl]" or three numbers (parse_direction).
  Vec3 direction(const std::string& k) {
    const toml::node* n = find(k, true);
    if (n->is_string()) return convert(k, [&] { return parse_direction(*n->value<std::string>(), key(k)); });
    if (const toml::array* a = n->as_array(); a && a->size() == 3) {
      std::string text = "[";
      for (std::size_t i = 0; i < 3; ++i) {
        const auto d = (*a)[i].value<double>();
        if (!d) break;
        text += (i ? ", " : "") + exact(*d);
        if (i == 2) return convert(k, [&] { return parse_direction(text + "]", key(k)); });
      }
    }
    fail(key(k) + " must be a direction such as \"[111]\" or [1, 1, 1]");
  }
  bool has(const std::string& k) const { return table_ && table_->get(k) != nullptr; }
  // A non-empty array of lengths (strings with a unit, or bare numbers in millimetres) or of numbers.
  std::vector<double> lengths(const std::string& k) { return array(k, true); }
  std::vector<double> numbers(const std::string& k) { return array(k, false); }

  // A tilt schedule: an array of [time (s), angle (degrees)] pairs.
  std::vector<TiltAngle> tilt(const std::string& k) {
    const toml::node* n = find(k, true);
    std::vector<TiltAngle> keys;
    if (const toml::array* a = n->as_array(); a && !a->empty()) {
      for (const toml::node& item : *a) {
        const toml::array* pair = item.as_array();
        if (!pair || pair->size() != 2 || !(*pair)[0].value<double>() || !(*pair)[1].value<double>()) break;
        keys.push_back({*(*pair)[0].value<double>(), *(*pair)[1].value<double>()});
      }
      if (keys.size() == a->size()) return keys;
    }
    fail(key(k) + " must be a list of [time (s), angle (degrees)] pairs such as [[0.02, 90], [0.06, 90]]");
  }

  std::vector<double> array(const std::string& k, bool lengths) {
    const toml::node* n = find(k, true);
    const std::string what = lengths ? "a list of lengths such as [\"15um\", \"30um\"]" : "a list of numbers such as [0.4, 0.6]";
    const toml::array* a = n->as_array();
    if (!a || a->empty()) fail(key(k) + " must be " + what);
    std::vector<double> values;
    for (const toml::node& item : *a) {
      if (lengths && item.is_string()) {
        values.push_back(convert(k, [&] { return parse_length(*item.value<std::string>(), key(k)); }));
      } else if (item.is_floating_point() || item.is_integer()) {
        values.push_back(*item.value<double>() * (lengths ? 1e-3 : 1.0));
      } else {
        fail(key(k) + " must be " + what);
      }
    }
    return values;
  }

  void reject_unknown() const {
    for (const auto& [k, v] : *table_) {
      if (!seen_.count(std::string(k.str()))) fail("unknown key " + key(std::string(k.str())));
    }
  }

 private:
  std::string name_, source_;
  const toml::table* table_ = nullptr;
  std::set<std::string> seen_;
};

}  // namespace

std::string wall_kind_name(WallKind kind) { return kind == WallKind::Sdf ? "sdf" : "particles"; }

WallKind parse_wall_kind(const std::string& name) {
  if (name == "particles") return WallKind::Particles;
  if (name == "sdf") return WallKind::Sdf;
  throw Error("unknown wall kind '" + name + "' (valid: particles, sdf)");
}

std::string side_name(surface::Region side) { return side == surface::Region::SideB ? "B" : "A"; }

surface::Region parse_side(const std::string& name) {
  if (name == "A") return surface::Region::SideA;
  if (name == "B") return surface::Region::SideB;
  throw Error("unknown side '" + name + "' (valid: A (f < 0, below the band), B (f > 0))");
}

Vec3 parse_direction(const std::string& text, const std::string& what) {
  const auto bad = [&]() -> Error {
    return Error(what + " = \"" + text + "\" is not a direction (allowed: \"[hkl]\" with one-digit indices such as "
                 "\"[001]\", \"[1-10]\" or \"[-1-1-1]\", or three numbers such as [0, 1, 1]; not all zero)");
  };
  if (text.size() < 2 || text.front() != '[' || text.back() != ']') throw bad();
  const std::string inside = text.substr(1, text.size() - 2);
  Vec3 v;
  if (inside.find_first_of(", ") != std::string::npos) {  // three numbers
    std::istringstream in(inside);
    for (int d = 0; d < 3; ++d) {
      if (d > 0 && !(in >> std::ws && in.peek() == ',' && in.get())) throw bad();
      if (!(in >> v[d])) throw bad();
    }
    if (!(in >> std::ws).eof()) throw bad();
  } else {  // Miller indices: an optional minus and one digit each
    std::size_t k = 0;
    for (int d = 0; d < 3; ++d) {
      const bool minus = k < inside.size() && inside[k] == '-';
      k += minus;
      if (k >= inside.size() || !std::isdigit(static_cast<unsigned char>(inside[k]))) throw bad();
      v[d] = (minus ? -1.0 : 1.0) * (inside[k++] - '0');
    }
    if (k != inside.size()) throw bad();
  }
  if (!v.allFinite() || !(v.norm() > 0.0)) throw bad();
  // A unit vector written out by to_toml reads back to the same bits.
  return std::abs(v.norm() - 1.0) <= 1e-15 ? v : Vec3(v / v.norm());
}

std::string direction_text(const Vec3& u) {
  return "[" + exact(u.x()) + ", " + exact(u.y()) + ", " + exact(u.z()) + "]";
}

dem::Vibration Protocol::vibration(double run_end) const {
  dem::Vibration v;
  if (!vibrates()) return v;
  v.direction = direction.value_or(up);
  v.frequency = frequency;
  v.sweep_to = sweep_to > 0.0 ? sweep_to : frequency;
  const double omega = 2.0 * std::numbers::pi * frequency;
  v.amplitude = amplitude > 0.0 ? amplitude : peak_acceleration * dem::kGravity / (omega * omega);
  v.start = start;
  v.stop = stop > 0.0 ? stop : run_end;
  return v;
}

dem::Vibration resolved_vibration(const SceneConfig& c) {
  return c.protocol.vibration(static_cast<double>(c.run.steps) * c.run.time_step);
}

dem::Rotation Protocol::rotation(const Vec3& centre) const {
  dem::Rotation r;
  if (!rotates()) return r;
  r.centre = centre;
  r.spin_axis = rotation_axis.value_or(up);
  r.spin_rate = rotation_rate * 2.0 * std::numbers::pi / 60.0;
  r.tilt_axis = tilt_axis;
  for (const TiltAngle& k : tilt) r.tilt.push_back({k.time, k.degrees * std::numbers::pi / 180.0});
  return r;
}

dem::Rotation resolved_rotation(const SceneConfig& c) {
  const surface::Box cube = surface::clip_box(c.shell);
  return c.protocol.rotation(0.5 * (cube.lo + cube.hi));
}

std::vector<TiltAngle> parse_tilt(const std::string& text, const std::string& what) {
  const auto bad = [&]() -> Error {
    return Error(what + " = \"" + text + "\" is not a tilt schedule (allowed: keys \"time:degrees\" separated by "
                 "commas, in seconds and degrees, such as \"0.02:90,0.06:90,0.08:0\")");
  };
  if (text.empty() || text.back() == ',') throw bad();
  std::vector<TiltAngle> keys;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::istringstream one(item);
    TiltAngle k;
    char colon = 0;
    if (!(one >> k.time >> colon >> k.degrees) || colon != ':' || !(one >> std::ws).eof()) throw bad();
    keys.push_back(k);
  }
  if (keys.empty()) throw bad();
  return keys;
}

namespace {

// A config's part: its stl path, relative to base_dir. A stored config (one with the part's
// fingerprint: a scene file's, a run directory's) names the STL it was packed from; moved to
// another folder or machine together with its STL, it finds that by its file name beside
// itself, also where the old path now holds another file (the fingerprint checks each).
std::shared_ptr<const surface::Part> load_config_part(const std::filesystem::path& stl, const std::string& fingerprint,
                                                      const std::filesystem::path& base_dir) {
  const std::filesystem::path given = stl.is_relative() ? base_dir / stl : stl;
  const std::filesystem::path beside = base_dir / stl.filename();
  if (fingerprint.empty() || beside == given) return surface::load_part(given, fingerprint);
  std::error_code ec;
  try {
    return surface::load_part(given, fingerprint);
  } catch (const Error&) {
    if (std::filesystem::exists(beside, ec)) return surface::load_part(beside, fingerprint);
    if (std::filesystem::exists(given, ec)) throw;
    throw Error("cannot open STL '" + given.string() + "', nor '" + beside.string() +
                "' (a scene or run directory finds its part where it was packed from or beside itself)");
  }
}

}  // namespace

SceneConfig parse_scene_config(const std::string& text, const std::string& source,
                               const std::filesystem::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw Error(source + ":" + std::to_string(e.source().begin.line) + ": " +
                std::string(e.description()));
  }
  for (const auto& [k, v] : root) {
    const std::string name(k.str());
    if (name != "cell" && name != "bed" && name != "material" && name != "run" && name != "protocol")
      throw Error(source + ": unknown table [" + name + "] (valid: cell, bed, material, run, protocol)");
  }
  SceneConfig c;
  Table cell(root, "cell", source);
  if (cell.has("stl")) {  // a user's part (PHYSICS.md §5.8)
    for (const char* k : {"type", "shell", "cells"})
      if (cell.has(k))
        cell.fail(std::string("cell.") + k + " does not apply to a part (cell.stl; allowed with it: size, thickness, stl_fingerprint)");
    const std::filesystem::path stl = cell.text("stl", true, "");
    const std::string fingerprint = cell.text("stl_fingerprint", false, "");
    c.shell.part = cell.convert("stl", [&] { return load_config_part(stl, fingerprint, base_dir); });
    c.shell.cell_size = cell.has("size") ? cell.length("size", true, 0.0) : c.shell.part->box.size().maxCoeff();
  } else {
    c.shell.type = cell.convert("type", [&] { return surface::parse_type(cell.text("type", true, "")); });
    c.shell.cell_size = cell.length("size", true, 0.0);
    c.shell.kind = cell.convert("shell", [&] { return surface::parse_shell_kind(cell.text("shell", true, "")); });
    c.shell.cells = cell.convert("cells", [&] { return surface::parse_cells(cell.text("cells", false, "1x1x1")); });
  }
  c.shell.thickness = cell.length("thickness", true, 0.0);
  cell.reject_unknown();

  Table bed(root, "bed", source);
  const bool log_normal = bed.has("d10") || bed.has("d50") || bed.has("d90");
  const bool table = bed.has("sizes") || bed.has("fractions");
  if (bed.has("diameter") + log_normal + table != 1)
    bed.fail("[bed] must give the size one way (allowed: diameter; or d10, d50 and d90 with optional d_min and "
             "d_max; or sizes with fractions)");
  if (!log_normal && (bed.has("d_min") || bed.has("d_max")))
    bed.fail("bed.d_min and bed.d_max truncate a log-normal: they go with bed.d10, bed.d50 and bed.d90 only");
  try {
    if (log_normal) {
      const double d10 = bed.length("d10", true, 0.0), d50 = bed.length("d50", true, 0.0), d90 = bed.length("d90", true, 0.0);
      const auto optional_length = [&](const char* k) {
        return bed.has(k) ? std::optional<double>(bed.length(k, true, 0.0)) : std::nullopt;
      };
      c.sizes = SizeDistribution::log_normal(d10, d50, d90, optional_length("d_min"), optional_length("d_max"));
    } else if (table) {
      const std::vector<double> sizes = bed.lengths("sizes"), fractions = bed.numbers("fractions");
      c.sizes = SizeDistribution::table(sizes, fractions);
    }
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.rfind(source + ": ", 0) == 0) throw;  // already names the source
    bed.fail(what);
  }
  c.diameter = c.sizes ? c.sizes->reference_diameter() : bed.length("diameter", true, 0.0);
  c.packing_fraction = bed.number("packing_fraction", true, 0.0);
  const std::int64_t seed = bed.integer("seed", true, 0);
  if (seed < 0) bed.fail("bed.seed = " + std::to_string(seed) + " must be >= 0");
  c.seed = static_cast<std::uint64_t>(seed);
  c.max_overlap = bed.number("max_overlap", false, c.max_overlap);
  c.kept_side = bed.convert("kept_side", [&] { return parse_side(bed.text("kept_side", false, "A")); });
  c.keep_unreachable_wall = bed.boolean("keep_unreachable_wall", false);
  bed.reject_unknown();

  Table mat(root, "material", source);
  c.material.youngs_modulus = mat.number("youngs_modulus", true, 0.0);
  c.material.poisson_ratio = mat.number("poisson_ratio", true, 0.0);
  c.material.density = mat.number("density", true, 0.0);
  c.material.friction = mat.number("friction", true, 0.0);
  c.material.rolling_friction = mat.number("rolling_friction", true, 0.0);
  c.material.restitution = mat.number("restitution", true, 0.0);
  c.material.cohesion_energy_density = joules_per_m3(mat.number("cohesion_kJ_per_m3", true, 0.0));
  c.material.coulomb_cap = mat.convert("coulomb_cap", [&] {
    return dem::parse_coulomb_cap(mat.text("coulomb_cap", false, dem::coulomb_cap_name(c.material.coulomb_cap)));
  });
  mat.reject_unknown();

  Table run(root, "run", source);
  c.run.time_step = run.number("time_step", true, 0.0);
  c.run.steps = run.integer("steps", true, 0);
  c.run.output_every = run.integer("output_every", true, 0);
  c.run.wall = run.convert("wall", [&] { return parse_wall_kind(run.text("wall", true, "")); });
  c.run.voxel = run.length("voxel", false, c.run.voxel);
  c.run.skin = run.length("skin", false, c.run.skin);
  c.run.checkpoint_every = run.number("checkpoint_every", false, c.run.checkpoint_every);
  c.run.stop_at_rest = run.boolean("stop_at_rest", c.run.stop_at_rest);
  c.run.always_cohesion_kernel = run.boolean("always_cohesion_kernel", false);
  c.run.always_rolling_kernel = run.boolean("always_rolling_kernel", false);
  c.run.list_frozen_pairs = run.boolean("list_frozen_pairs", false);
  run.reject_unknown();

  if (root.get("protocol")) {
    Table pro(root, "protocol", source);
    Protocol& p = c.protocol;
    if (pro.has("up")) p.up = pro.direction("up");
    const bool any_vibration_key = pro.has("vibration_amplitude") || pro.has("vibration_peak_acceleration") ||
                                   pro.has("vibration_direction") || pro.has("vibration_start") ||
                                   pro.has("vibration_stop") || pro.has("vibration_sweep_to");
    if (pro.has("vibration_frequency")) {
      p.frequency = pro.number("vibration_frequency", true, 0.0);
      if (!(p.frequency > 0.0))
        pro.fail("protocol.vibration_frequency = " + exact(p.frequency) + " Hz is not allowed (allowed: > 0)");
      if (pro.has("vibration_amplitude") == pro.has("vibration_peak_acceleration"))
        pro.fail("give exactly one of protocol.vibration_amplitude and protocol.vibration_peak_acceleration");
      p.amplitude = pro.length("vibration_amplitude", false, 0.0);
      p.peak_acceleration = pro.number("vibration_peak_acceleration", false, 0.0);
      if (pro.has("vibration_direction")) p.direction = pro.direction("vibration_direction");
      p.start = pro.number("vibration_start", false, 0.0);
      p.stop = pro.number("vibration_stop", false, 0.0);
      p.sweep_to = pro.number("vibration_sweep_to", false, 0.0);
      if (pro.has("vibration_stop") && !(p.stop > 0.0)) pro.fail("protocol.vibration_stop = " + exact(p.stop) + " s is not allowed (allowed: > vibration_start)");
      if (pro.has("vibration_sweep_to") && !(p.sweep_to > 0.0)) pro.fail("protocol.vibration_sweep_to = " + exact(p.sweep_to) + " Hz is not allowed (allowed: > 0)");
    } else if (any_vibration_key) {
      pro.fail("the vibration keys need protocol.vibration_frequency (Hz)");
    }
    p.rotation_rate = pro.number("rotation_rate", false, 0.0);
    if (pro.has("rotation_axis")) p.rotation_axis = pro.direction("rotation_axis");
    if (pro.has("tilt_axis")) p.tilt_axis = pro.direction("tilt_axis");
    if (pro.has("tilt")) p.tilt = pro.tilt("tilt");
    pro.reject_unknown();
  }
  try {
    validate(c);
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
  return c;
}

SceneConfig read_scene_config(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read scene config '" + path.string() + "'");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene_config(text.str(), path.string(), path.parent_path());
}

namespace {
void validate_vibration(const SceneConfig& c) {
  const Protocol& p = c.protocol;
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!p.vibrates()) return;
  if (!positive(p.frequency))
    throw Error("protocol.vibration_frequency = " + exact(p.frequency) + " Hz is not allowed (allowed: > 0)");
  if ((p.amplitude > 0.0) == (p.peak_acceleration > 0.0) || !std::isfinite(p.amplitude) ||
      !std::isfinite(p.peak_acceleration) || p.amplitude < 0.0 || p.peak_acceleration < 0.0)
    throw Error("protocol.vibration_amplitude = " + exact(p.amplitude) + " m, protocol.vibration_peak_acceleration = " +
                exact(p.peak_acceleration) + " g: exactly one must be given, and > 0");
  if (!(p.start >= 0.0) || !std::isfinite(p.start))
    throw Error("protocol.vibration_start = " + exact(p.start) + " s is not allowed (allowed: >= 0)");
  const dem::Vibration v = resolved_vibration(c);
  if (!(v.stop > v.start) || !std::isfinite(v.stop))
    throw Error("protocol.vibration_stop = " + exact(v.stop) + " s is not allowed (allowed: after vibration_start = " +
                exact(v.start) + " s" + (p.stop > 0.0 ? "" : "; unset, it is the run's end") + ")");
  if (!positive(v.sweep_to))
    throw Error("protocol.vibration_sweep_to = " + exact(v.sweep_to) + " Hz is not allowed (allowed: > 0)");
  try {
    dem::validate(v);
  } catch (const Error& e) {
    throw Error(std::string("protocol: ") + e.what());
  }
}

void validate_rotation(const SceneConfig& c) {
  const Protocol& p = c.protocol;
  if (!std::isfinite(p.rotation_rate))
    throw Error("protocol.rotation_rate = " + exact(p.rotation_rate) + " rpm is not allowed (allowed: a finite number)");
  const double run_end = static_cast<double>(c.run.steps) * c.run.time_step;
  for (std::size_t k = 0; k < p.tilt.size(); ++k) {
    const TiltAngle& key = p.tilt[k];
    if (!std::isfinite(key.time) || key.time < 0.0 || (k > 0 && !(key.time > p.tilt[k - 1].time)) ||
        key.time > run_end)
      throw Error("protocol.tilt key " + std::to_string(k + 1) + " at " + exact(key.time) +
                  " s is not allowed (allowed: 0 s to the run's end, " + exact(run_end) +
                  " s, each later than the one before)");
    if (!std::isfinite(key.degrees) || std::abs(key.degrees) > 3600.0)
      throw Error("protocol.tilt key " + std::to_string(k + 1) + " angle " + exact(key.degrees) +
                  " degrees is not allowed (allowed: -3600 to 3600)");
  }
  if (!p.rotates()) return;
  try {
    dem::validate(resolved_rotation(c));
  } catch (const Error& e) {
    throw Error(std::string("protocol: ") + e.what());
  }
}
}  // namespace

void validate(const SceneConfig& c) {
  surface::validate(c.shell);
  if (c.shell.part && c.kept_side != surface::Region::SideA)
    throw Error("bed.kept_side = \"B\" does not apply to a part: its powder is the space outside the solid (allowed: A)");
  dem::validate(c.material);
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(c.diameter) || c.diameter > c.shell.cell_size / 4.0)
    throw Error("bed.diameter = " + exact(c.diameter) + " m is not allowed (allowed: 0 < d_p <= L/4)");
  if (c.sizes && c.sizes->d_max() > c.shell.cell_size / 4.0)
    throw Error("bed: the largest diameter " + um_text(c.sizes->d_max()) + " is not allowed (allowed: up to L/4 = " +
                um_text(c.shell.cell_size / 4.0) + ")");
  {
    // A rough count (the box, φ of it solid) keeps a far-reaching distribution or a large part
    // from asking for more spheres than any machine holds.
    const double box = surface::clip_box(c.shell).volume();
    const double per_volume =
        c.sizes ? c.sizes->spheres_per_volume() : 6.0 / (std::numbers::pi * c.diameter * c.diameter * c.diameter);
    const double count = c.packing_fraction * box * per_volume;
    if (count > kMaxBedSpheres)
      throw Error("bed: the box holds about " + exact(std::round(count / 1e6)) + " million spheres (allowed: up to " +
                  exact(kMaxBedSpheres / 1e6) + " million): " +
                  (c.sizes ? "raise d_min or use a smaller box" : "use larger spheres or a smaller box"));
  }
  if (c.sizes && c.diameter != c.sizes->reference_diameter())
    throw Error("bed.diameter = " + exact(c.diameter) + " m differs from the size distribution's reference diameter " +
                exact(c.sizes->reference_diameter()) + " m");
  if (!(c.packing_fraction > 0.0 && c.packing_fraction <= 0.63))
    throw Error("bed.packing_fraction = " + exact(c.packing_fraction) + " is not allowed (allowed: 0 < phi <= 0.63)");
  if (!(c.max_overlap > 0.0 && c.max_overlap < 0.5))
    throw Error("bed.max_overlap = " + exact(c.max_overlap) + " is not allowed (allowed: 0 < x < 0.5 of the smaller diameter)");
  if (!positive(c.run.time_step))
    throw Error("run.time_step = " + exact(c.run.time_step) + " s must be positive");
  if (c.run.steps < 1) throw Error("run.steps = " + std::to_string(c.run.steps) + " must be >= 1");
  if (c.run.output_every < 1)
    throw Error("run.output_every = " + std::to_string(c.run.output_every) + " must be >= 1");
  if (!positive(c.run.voxel) || c.run.voxel > c.shell.thickness)
    throw Error("run.voxel = " + exact(c.run.voxel) + " m is not allowed (allowed: 0 < voxel <= shell thickness)");
  if (!positive(c.run.skin) || c.run.skin > c.diameter)
    throw Error("run.skin = " + exact(c.run.skin) + " m is not allowed (allowed: 0 < skin <= d_p)");
  if (!positive(c.run.checkpoint_every))
    throw Error("run.checkpoint_every = " + exact(c.run.checkpoint_every) + " s must be positive");
  const Protocol& p = c.protocol;
  if (!p.up.allFinite() || std::abs(p.up.norm() - 1.0) > 1e-12)
    throw Error("protocol.up must be a unit direction");
  validate_vibration(c);
  validate_rotation(c);
}

namespace {
// The [bed] keys of the size: diameter, or the distribution (its truncation resolved).
std::string bed_sizes_toml(const SceneConfig& c) {
  const auto len = [](double v) { return "\"" + exact(v) + "m\""; };
  std::ostringstream s;
  if (!c.sizes) {
    s << "diameter = " << len(c.diameter) << "\n";
    return s.str();
  }
  const SizeDistribution& d = *c.sizes;
  s << "# d_p = " << exact(c.diameter) << " m, the volume median of the distribution below\n";
  if (d.is_table()) {
    s << "sizes = [";
    for (std::size_t k = 0; k < d.sizes().size(); ++k) s << (k ? ", " : "") << len(d.sizes()[k]);
    s << "]\nfractions = [";
    for (std::size_t k = 0; k < d.sizes().size(); ++k) s << (k ? ", " : "") << exact(d.volume_fractions()[k]);
    s << "]\n";
  } else {
    s << "# log-normal by volume: mu = ln(" << exact(std::exp(d.mu())) << " m), sigma = " << exact(d.sigma()) << "\n"
      << "d10 = " << len(d.d10()) << "\nd50 = " << len(d.d50()) << "\nd90 = " << len(d.d90()) << "\n"
      << "d_min = " << len(d.d_min()) << "\nd_max = " << len(d.d_max()) << "\n";
  }
  return s.str();
}
}  // namespace

std::string to_toml(const SceneConfig& c) {
  const auto len = [](double v) { return "\"" + exact(v) + "m\""; };
  const auto yes = [](bool b) { return b ? "true" : "false"; };
  std::ostringstream s;
  s << "[cell]\n";
  if (c.shell.part) {
    s << "stl = " << toml::value<std::string>(c.shell.part->source.string()) << "\n"
      << "stl_fingerprint = \"" << c.shell.part->fingerprint << "\"\n"
      << "size = " << len(c.shell.cell_size) << "\n"
      << "thickness = " << len(c.shell.thickness) << "\n\n";
  } else {
    s << "type = \"" << surface::type_name(c.shell.type) << "\"\n"
      << "size = " << len(c.shell.cell_size) << "\n"
      << "thickness = " << len(c.shell.thickness) << "\n"
      << "shell = \"" << surface::shell_kind_name(c.shell.kind) << "\"\n"
      << "cells = \"" << c.shell.cells[0] << "x" << c.shell.cells[1] << "x" << c.shell.cells[2] << "\"\n\n";
  }
  s << "[bed]\n"
    << bed_sizes_toml(c)
    << "packing_fraction = " << exact(c.packing_fraction) << "\n"
    << "seed = " << c.seed << "\n"
    << "max_overlap = " << exact(c.max_overlap) << "\n"
    << "kept_side = \"" << side_name(c.kept_side) << "\"\n"
    << "keep_unreachable_wall = " << yes(c.keep_unreachable_wall) << "\n\n"
    << "[material]\n"
    << "youngs_modulus = " << exact(c.material.youngs_modulus) << "\n"
    << "poisson_ratio = " << exact(c.material.poisson_ratio) << "\n"
    << "density = " << exact(c.material.density) << "\n"
    << "friction = " << exact(c.material.friction) << "\n"
    << "rolling_friction = " << exact(c.material.rolling_friction) << "\n"
    << "restitution = " << exact(c.material.restitution) << "\n"
    << "cohesion_kJ_per_m3 = " << exact(kilojoules_per_m3(c.material.cohesion_energy_density)) << "\n"
    << "coulomb_cap = \"" << dem::coulomb_cap_name(c.material.coulomb_cap) << "\"\n\n"
    << "[run]\n"
    << "time_step = " << exact(c.run.time_step) << "\n"
    << "steps = " << c.run.steps << "\n"
    << "output_every = " << c.run.output_every << "\n"
    << "wall = \"" << wall_kind_name(c.run.wall) << "\"\n"
    << "voxel = " << len(c.run.voxel) << "\n"
    << "skin = " << len(c.run.skin) << "\n"
    << "checkpoint_every = " << exact(c.run.checkpoint_every) << "\n"
    << "stop_at_rest = " << yes(c.run.stop_at_rest) << "\n"
    << "always_cohesion_kernel = " << yes(c.run.always_cohesion_kernel) << "\n"
    << "always_rolling_kernel = " << yes(c.run.always_rolling_kernel) << "\n"
    << "list_frozen_pairs = " << yes(c.run.list_frozen_pairs) << "\n\n";
  const Protocol& p = c.protocol;
  s << "[protocol]\n"
    << "up = \"" << direction_text(p.up) << "\"\n";
  if (p.vibrates()) {
    const dem::Vibration v = resolved_vibration(c);
    if (p.peak_acceleration > 0.0)
      s << "# vibration_peak_acceleration = " << exact(p.peak_acceleration) << " (g), as given: the amplitude below\n";
    s << "vibration_frequency = " << exact(v.frequency) << "\n"
      << "vibration_amplitude = " << len(v.amplitude) << "\n"
      << "vibration_direction = \"" << direction_text(v.direction) << "\"\n"
      << "vibration_start = " << exact(v.start) << "\n"
      << "vibration_stop = " << exact(v.stop) << "\n"
      << "vibration_sweep_to = " << exact(v.sweep_to) << "\n";
  }
  if (p.rotates()) {
    s << "rotation_rate = " << exact(p.rotation_rate) << "\n"
      << "rotation_axis = \"" << direction_text(p.rotation_axis.value_or(p.up)) << "\"\n"
      << "tilt_axis = \"" << direction_text(p.tilt_axis) << "\"\n";
    if (!p.tilt.empty()) {
      s << "tilt = [";
      for (std::size_t k = 0; k < p.tilt.size(); ++k)
        s << (k ? ", " : "") << "[" << exact(p.tilt[k].time) << ", " << exact(p.tilt[k].degrees) << "]";
      s << "]\n";
    }
  }
  return s.str();
}

}  // namespace tpms::packing
