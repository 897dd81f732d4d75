#include "packing/scene_config.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "common/units.hpp"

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

SceneConfig parse_scene_config(const std::string& text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw Error(source + ":" + std::to_string(e.source().begin.line) + ": " +
                std::string(e.description()));
  }
  for (const auto& [k, v] : root) {
    const std::string name(k.str());
    if (name != "cell" && name != "bed" && name != "material" && name != "run")
      throw Error(source + ": unknown table [" + name + "] (valid: cell, bed, material, run)");
  }
  SceneConfig c;
  Table cell(root, "cell", source);
  c.shell.type = cell.convert("type", [&] { return surface::parse_type(cell.text("type", true, "")); });
  c.shell.cell_size = cell.length("size", true, 0.0);
  c.shell.thickness = cell.length("thickness", true, 0.0);
  c.shell.kind = cell.convert("shell", [&] { return surface::parse_shell_kind(cell.text("shell", true, "")); });
  c.shell.cells = cell.convert("cells", [&] { return surface::parse_cells(cell.text("cells", false, "1x1x1")); });
  cell.reject_unknown();

  Table bed(root, "bed", source);
  c.diameter = bed.length("diameter", true, 0.0);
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
  return parse_scene_config(text.str(), path.string());
}

void validate(const SceneConfig& c) {
  surface::validate(c.shell);
  dem::validate(c.material);
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(c.diameter) || c.diameter > c.shell.cell_size / 4.0)
    throw Error("bed.diameter = " + exact(c.diameter) + " m is not allowed (allowed: 0 < d_p <= L/4)");
  if (!(c.packing_fraction > 0.0 && c.packing_fraction <= 0.63))
    throw Error("bed.packing_fraction = " + exact(c.packing_fraction) + " is not allowed (allowed: 0 < phi <= 0.63)");
  if (!(c.max_overlap > 0.0 && c.max_overlap < 0.5))
    throw Error("bed.max_overlap = " + exact(c.max_overlap) + " is not allowed (allowed: 0 < x < 0.5 of d_p)");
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
}

std::string to_toml(const SceneConfig& c) {
  const auto len = [](double v) { return "\"" + exact(v) + "m\""; };
  const auto yes = [](bool b) { return b ? "true" : "false"; };
  std::ostringstream s;
  s << "[cell]\n"
    << "type = \"" << surface::type_name(c.shell.type) << "\"\n"
    << "size = " << len(c.shell.cell_size) << "\n"
    << "thickness = " << len(c.shell.thickness) << "\n"
    << "shell = \"" << surface::shell_kind_name(c.shell.kind) << "\"\n"
    << "cells = \"" << c.shell.cells[0] << "x" << c.shell.cells[1] << "x" << c.shell.cells[2] << "\"\n\n"
    << "[bed]\n"
    << "diameter = " << len(c.diameter) << "\n"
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
    << "list_frozen_pairs = " << yes(c.run.list_frozen_pairs) << "\n";
  return s.str();
}

}  // namespace tpms::packing
