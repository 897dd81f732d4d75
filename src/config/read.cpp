// Reading a scene config: the command-line settings laid over the TOML, then every table key
// by key as the key table (config/keys.cpp) declares it, the groups, and validate().
#include <fstream>
#include <map>
#include <sstream>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "common/toml_table.hpp"
#include "config/keys.hpp"

namespace tpms::config {
namespace {

using Options = std::map<std::string, std::string>;  // "table.key" → the option that set it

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

// One key read as its kind, checked against its range, and set.
void read_key(TomlTable& t, const Key& k, SceneConfig& c) {
  const std::string name = k.name;
  const std::string unit = *k.unit ? std::string(" ") + k.unit : std::string();
  const std::string allowed = k.range.text() + (*k.word ? std::string(" or \"") + k.word + "\"" : std::string());
  const auto check = [&](double v, const std::string& text) {
    if (k.has_range && !k.range.contains(v)) t.not_allowed(name, text + unit, allowed);
  };
  const auto set_text = [&](const std::string& text) {
    try {
      k.set_text(c, text, t.what(name));
    } catch (const Error& e) {
      t.fail(name, e.what());
    }
  };
  switch (k.kind) {
    case Kind::Number:
      if (const auto v = t.number(name, k.required)) check(*v, exact(*v)), k.set_number(c, *v * k.scale);
      return;
    case Kind::Length:
      if (const auto v = t.length(name, k.required)) check(*v, exact(*v)), k.set_number(c, *v);
      return;
    case Kind::Integer:
      if (const auto v = t.integer(name, k.required))
        check(static_cast<double>(*v), std::to_string(*v)), k.set_integer(c, *v);
      return;
    case Kind::Bool:
      if (const auto v = t.boolean(name, k.required)) k.set_bool(c, *v);
      return;
    case Kind::Text:
      if (const auto v = t.text(name, k.required)) t.convert(name, [&] { return k.set_text(c, *v, t.what(name)), 0; });
      return;
    case Kind::Direction:
      if (const auto v = t.text_or_numbers(name, k.required, "a direction such as \"[111]\" or [1, 1, 1]"))
        set_text(*v);
      return;
    case Kind::Tilt: {
      const toml::node* n = t.find(name, k.required);
      if (!n) return;
      if (n->is_string()) return set_text(*n->value<std::string>());
      const auto pairs = t.pairs(name, "a list of [time (s), angle (degrees)] pairs such as [[0.02, 90], [0.06, 90]]");
      std::string text;
      for (const auto& [time, degrees] : *pairs) text += (text.empty() ? "" : ",") + exact(time) + ":" + exact(degrees);
      return set_text(text);
    }
    case Kind::NumberOrWord: {
      const toml::node* n = t.find(name, k.required);
      if (!n) return;
      if (const auto text = n->value<std::string>(); n->is_string()) {
        if (*text != k.word) t.not_allowed(name, "\"" + *text + "\"", allowed);
        return set_text(*text);
      }
      if (!n->is_number()) t.fail(name, t.what(name) + " must be a number or \"" + k.word + "\"");
      if (const auto v = t.number(name, true)) check(*v, exact(*v)), k.set_number(c, *v * k.scale);
      return;
    }
    case Kind::Lengths:
    case Kind::Numbers: return;  // only in groups
  }
}

void read_plain_keys(TomlTable& t, SceneConfig& c) {
  for (const Key& k : keys())
    if (t.name() == k.table && k.plain() && !k.by_group) read_key(t, k, c);
}

const Key& key(const char* path) { return *find_key(path); }

// [cell]: a TPMS cell, or a user's part (PHYSICS.md §5.8).
void read_cell(TomlTable& cell, SceneConfig& c, const std::filesystem::path& base_dir,
               const std::shared_ptr<const surface::Part>& known_part) {
  if (cell.has("stl")) {
    for (const char* k : {"type", "shell", "cells", "periodic"})
      if (cell.has(k))
        cell.fail(std::string("cell.") + k +
                  " does not apply to a part (cell.stl; allowed with it: size, thickness, stl_fingerprint)");
    const std::filesystem::path stl = *cell.text("stl", true);
    const std::string fingerprint = cell.text("stl_fingerprint", false).value_or("");
    if (known_part && known_part->source == stl && known_part->fingerprint == fingerprint) c.shell.part = known_part;
    else c.shell.part = cell.convert("stl", [&] { return load_config_part(stl, fingerprint, base_dir); });
    if (cell.has("size")) read_key(cell, key("cell.size"), c);
    else c.shell.cell_size = c.shell.part->box.size().maxCoeff();
  } else {
    for (const char* k : {"cell.type", "cell.size", "cell.shell", "cell.cells"}) read_key(cell, key(k), c);
  }
}

// [bed]'s size: one sphere diameter, a log-normal through D10/D50/D90, or a table.
void read_bed_sizes(TomlTable& bed, SceneConfig& c, const std::string& source) {
  const bool log_normal = bed.has("d10") || bed.has("d50") || bed.has("d90");
  const bool table = bed.has("sizes") || bed.has("fractions");
  if (bed.has("diameter") + log_normal + table != 1)
    bed.fail(
        "[bed] must give the size one way (allowed: diameter; or d10, d50 and d90 with optional d_min and "
        "d_max; or sizes with fractions)");
  if (!log_normal && (bed.has("d_min") || bed.has("d_max")))
    bed.fail("bed.d_min and bed.d_max truncate a log-normal: they go with bed.d10, bed.d50 and bed.d90 only");
  try {
    if (log_normal) {
      const double d10 = *bed.length("d10", true), d50 = *bed.length("d50", true), d90 = *bed.length("d90", true);
      c.sizes = SizeDistribution::log_normal(d10, d50, d90, bed.length("d_min", false), bed.length("d_max", false));
    } else if (table) {
      const std::vector<double> sizes = bed.lengths("sizes"), fractions = bed.numbers("fractions");
      c.sizes = SizeDistribution::table(sizes, fractions);
    }
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.rfind(source + ": ", 0) == 0) throw;  // already names the source
    bed.fail(what);
  }
  c.diameter = c.sizes ? c.sizes->reference_diameter() : *bed.length("diameter", true);
}

// [protocol]: the vibration keys need a frequency, and a frequency one of amplitude and peak
// acceleration; the axes of a rotation given as options need a rotation.
void check_protocol(const TomlTable& pro, const SceneConfig& c) {
  const std::vector<std::string> vibration = {"vibration_amplitude", "vibration_peak_acceleration",
                                              "vibration_direction", "vibration_start",
                                              "vibration_stop",      "vibration_sweep_to"};
  bool any = false, by_option = false;
  for (const std::string& k : vibration) any |= pro.has(k), by_option |= pro.from_option(k);
  if (!pro.has("vibration_frequency")) {
    if (by_option)
      throw Error("the vibration options need --vibration-frequency (or protocol.vibration_frequency in the config)");
    if (any) pro.fail("the vibration keys need protocol.vibration_frequency (Hz)");
  } else if (pro.has("vibration_amplitude") == pro.has("vibration_peak_acceleration")) {
    if (pro.from_option("vibration_frequency"))
      throw Error(
          "--vibration-frequency needs --vibration-amplitude or --vibration-peak-acceleration (or "
          "protocol.vibration_amplitude or protocol.vibration_peak_acceleration in the config): exactly "
          "one must be given");
    pro.fail("give exactly one of protocol.vibration_amplitude and protocol.vibration_peak_acceleration");
  }
  if ((pro.from_option("rotation_axis") || pro.from_option("tilt_axis")) && !c.protocol.rotates())
    throw Error(
        "--rotation-axis and --tilt-axis need --rotation-rate or --tilt (or protocol.rotation_rate or "
        "protocol.tilt in the config)");
}

// A setting's value as the TOML node its key takes: the value read as TOML where that gives
// such a node, else the text as a string.
void set_node(toml::table& table, const Key& k, const std::string& value) {
  toml::table parsed;
  bool fits = false;
  try {
    parsed = toml::parse("v = " + value);
    const toml::node& n = *parsed.get("v");
    const toml::array* a = n.as_array();
    switch (k.kind) {
      case Kind::Number:
      case Kind::Integer:
      case Kind::Bool: fits = true; break;
      case Kind::Text: fits = n.is_string(); break;
      case Kind::NumberOrWord: fits = n.is_number() || n.is_string(); break;
      case Kind::Length: fits = n.is_string() || n.is_number(); break;
      case Kind::Direction: fits = n.is_string() || (a && a->size() == 3); break;
      case Kind::Tilt: fits = n.is_string() || (a && !a->empty() && a->front().is_array()); break;
      case Kind::Lengths:
      case Kind::Numbers: fits = a != nullptr; break;
    }
  } catch (const toml::parse_error&) {
  }
  if (!fits) {
    table.insert_or_assign(k.name, value);
    return;
  }
  parsed.get("v")->visit([&](auto&& node) { table.insert_or_assign(k.name, node); });
}

// The settings laid over root, each replacing its key (and the key it replaces); two settings
// that replace each other are an error. Returns which option set which key.
Options apply_settings(toml::table& root, const Settings& settings) {
  Options options;
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const Key* k = find_key(settings[i].key);
    if (!k) throw Error("unknown key " + settings[i].key);
    for (std::size_t j = 0; j < i; ++j)
      if (*k->replaces && settings[j].key == std::string(k->table) + "." + k->replaces)
        throw Error("give one of " + settings[j].option + " and " + settings[i].option + ", not both");
    if (!root.contains(k->table)) root.insert(k->table, toml::table{});
    toml::table* table = root.get(k->table)->as_table();
    if (!table) throw Error("[" + std::string(k->table) + "] must be a table");
    set_node(*table, *k, settings[i].value);
    if (*k->replaces) table->erase(k->replaces);
    options[settings[i].key] = settings[i].option;
  }
  return options;
}

SceneConfig read_config(toml::table root, const std::string& source, const std::filesystem::path& base_dir,
                        const Settings& settings, const std::shared_ptr<const surface::Part>& known_part) {
  const Options options = apply_settings(root, settings);
  for (const auto& [k, v] : root) {
    const std::string name(k.str());
    if (std::find_if(tables().begin(), tables().end(), [&](const char* t) { return name == t; }) == tables().end())
      throw Error(source + ": unknown table [" + name + "] (valid: cell, bed, material, run, protocol)");
  }
  SceneConfig c;
  for (const char* name : tables()) {
    TomlTable t(root, name, source, std::string_view(name) != "protocol", &options);
    if (t.name() == "cell") read_cell(t, c, base_dir, known_part);
    if (t.name() == "bed") read_bed_sizes(t, c, source);
    read_plain_keys(t, c);
    if (t.name() == "protocol") check_protocol(t, c);
    t.reject_unknown();
  }
  try {
    validate(c);
  } catch (const Error& e) {
    // What no single key checks: named with the file and the settings laid over it.
    std::string with;
    for (const Setting& t : settings)
      with += (with.empty() ? " with " : ", ") + t.option + (t.option.rfind("--set ", 0) == 0 ? "=" : " ") + t.value;
    throw Error(source + with + ": " + e.what());
  }
  return c;
}

}  // namespace

Setting parse_set(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--set '" + text + "' is not a setting (allowed: table.key=value, e.g. run.steps=1000)");
  const std::string path = text.substr(0, eq);
  if (!find_key(path)) {
    std::string allowed;
    for (const Key& k : keys()) allowed += (allowed.empty() ? "" : ", ") + k.path();
    throw Error("--set " + path + ": unknown key (allowed: " + allowed + ")");
  }
  return {path, text.substr(eq + 1), "--set " + path};
}

SceneConfig parse_scene_config(const std::string& text, const std::string& source,
                               const std::filesystem::path& base_dir, const Settings& settings) {
  return read_config(parse_toml(text, source), source, base_dir, settings, nullptr);
}

SceneConfig read_scene_config(const std::filesystem::path& path, const Settings& settings) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read scene config '" + path.string() + "'");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene_config(text.str(), path.string(), path.parent_path(), settings);
}

SceneConfig with_settings(const SceneConfig& c, const Settings& settings, const std::string& source) {
  if (settings.empty()) return c;
  return read_config(parse_toml(to_toml(c), source), source, {}, settings, c.shell.part);
}

void check_run_settings(const Settings& settings) {
  for (const Setting& s : settings)
    if (s.key.rfind("cell.", 0) == 0 || s.key.rfind("bed.", 0) == 0)
      throw Error(s.option + ": the scene's [cell] and [bed] are fixed (pack another scene to change them)");
}

SceneConfig with_run_settings(const SceneConfig& scene, const Settings& settings, const std::string& source) {
  check_run_settings(settings);
  return with_settings(scene, settings, source);
}

}  // namespace tpms::config
