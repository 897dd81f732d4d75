// to_toml: the resolved config, key by key in the key table's order (config/keys.cpp).
#include <toml++/toml.h>
#include <cmath>
#include <sstream>

#include "common/number_text.hpp"
#include "config/keys.hpp"
#include "config/write_groups.hpp"

namespace tpms::config {
namespace {

std::string length_text(double metres) { return "\"" + exact(metres) + "m\""; }

// A plain key's line: "name = value".
std::string key_line(const Key& k, const SceneConfig& c) {
  std::string value;
  if (k.holds_word(c)) value = "\"" + k.get_text(c) + "\"";
  else if (k.get_number)
    value = k.kind == Kind::Length ? length_text(k.get_number(c)) : exact(k.get_number(c) / k.scale);
  else if (k.get_integer) value = std::to_string(k.get_integer(c));
  else if (k.get_bool) value = k.get_bool(c) ? "true" : "false";
  else value = "\"" + k.get_text(c) + "\"";
  return std::string(k.name) + " = " + value + "\n";
}

}  // namespace

std::string write_part_keys(const SceneConfig& c) {
  std::ostringstream s;
  s << "stl = " << toml::value<std::string>(c.shell.part->source.string()) << "\n"
    << "stl_fingerprint = \"" << c.shell.part->fingerprint << "\"\n";
  return s.str();
}

std::string write_bed_sizes(const SceneConfig& c) {
  std::ostringstream s;
  if (!c.sizes) {
    s << "diameter = " << length_text(c.diameter) << "\n";
    return s.str();
  }
  const SizeDistribution& d = *c.sizes;
  s << "# d_p = " << exact(c.diameter) << " m, the volume median of the distribution below\n";
  if (d.is_table()) {
    s << "sizes = [";
    for (std::size_t k = 0; k < d.sizes().size(); ++k) s << (k ? ", " : "") << length_text(d.sizes()[k]);
    s << "]\nfractions = [";
    for (std::size_t k = 0; k < d.sizes().size(); ++k) s << (k ? ", " : "") << exact(d.volume_fractions()[k]);
    s << "]\n";
  } else {
    s << "# log-normal by volume: mu = ln(" << exact(std::exp(d.mu())) << " m), sigma = " << exact(d.sigma()) << "\n"
      << "d10 = " << length_text(d.d10()) << "\nd50 = " << length_text(d.d50()) << "\nd90 = " << length_text(d.d90())
      << "\n"
      << "d_min = " << length_text(d.d_min()) << "\nd_max = " << length_text(d.d_max()) << "\n";
  }
  return s.str();
}

std::string write_peak_acceleration_note(const SceneConfig& c) {
  const Protocol& p = c.protocol;
  if (!p.vibrates() || !(p.peak_acceleration > 0.0)) return "";
  return "# vibration_peak_acceleration = " + exact(p.peak_acceleration) + " (g), as given: the amplitude below\n";
}

std::string write_tilt(const SceneConfig& c) {
  std::string s = "tilt = [";
  const std::vector<TiltAngle>& tilt = c.protocol.tilt;
  for (std::size_t k = 0; k < tilt.size(); ++k)
    s += (k ? ", " : "") + std::string("[") + exact(tilt[k].time) + ", " + exact(tilt[k].degrees) + "]";
  return s + "]\n";
}

std::string to_toml(const SceneConfig& c) {
  std::string s;
  for (const char* table : tables()) {
    if (!s.empty()) s += "\n";
    s += "[" + std::string(table) + "]\n";
    for (const Key& k : keys()) {
      if (std::string_view(k.table) != table || (k.written && !k.written(c))) continue;
      s += k.write ? k.write(c) : key_line(k, c);
    }
  }
  return s;
}

}  // namespace tpms::config
