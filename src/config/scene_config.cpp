#include "config/scene_config.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <sstream>

#include "common/error.hpp"
#include "common/named_values.hpp"
#include "common/number_text.hpp"

namespace tpms::config {

namespace {
constexpr std::array<NamedValue<WallKind>, 2> kWallKinds = {
    {{WallKind::Particles, "particles"}, {WallKind::Sdf, "sdf"}}};
constexpr std::array<NamedValue<surface::Region>, 2> kSides = {
    {{surface::Region::SideA, "A", "f < 0, below the band"}, {surface::Region::SideB, "B", "f > 0"}}};
constexpr std::array<NamedValue<BedRelax>, 3> kBedRelaxes = {
    {{BedRelax::Fire, "fire", "overlaps relaxed away, the bed at rest"},
     {BedRelax::ContactLaw, "contact_law", "then run with the material's contact law, cohesion included"},
     {BedRelax::Gravity, "gravity", "then settled under gravity with the material's contact law, cut to the box"}}};
}  // namespace

std::string wall_kind_name(WallKind kind) { return name_of(kWallKinds, kind); }
WallKind parse_wall_kind(const std::string& name) { return value_named(kWallKinds, name, "wall kind"); }
std::string side_name(surface::Region side) { return name_of(kSides, side); }
surface::Region parse_side(const std::string& name) { return value_named(kSides, name, "side"); }
std::string bed_relax_name(BedRelax relax) { return name_of(kBedRelaxes, relax); }
BedRelax parse_bed_relax(const std::string& name) { return value_named(kBedRelaxes, name, "bed relaxation"); }

Vec3 parse_direction(const std::string& text, const std::string& what) {
  const auto bad = [&]() -> Error {
    return Error(what + " = \"" + text +
                 "\" is not a direction (allowed: \"[hkl]\" with one-digit indices such as "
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
    return Error(what + " = \"" + text +
                 "\" is not a tilt schedule (allowed: keys \"time:degrees\" separated by "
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

std::string tilt_text(const std::vector<TiltAngle>& tilt) {
  std::string s;
  for (const TiltAngle& k : tilt) s += (s.empty() ? "" : ",") + exact(k.time) + ":" + exact(k.degrees);
  return s;
}

bool same_bed(const SceneConfig& a, const SceneConfig& b) {
  SceneConfig a_on_b = a;
  // A poured bed's packing fraction is its material's (PHYSICS.md §10).
  if (!(a.poured_packing && b.poured_packing)) a_on_b.material = b.material;
  a_on_b.run = b.run;
  a_on_b.protocol = b.protocol;
  return to_toml(a_on_b) == to_toml(b);
}

SceneConfig at_size(SceneConfig c, double size_dp) {
  const double ratio = size_dp * c.diameter / c.shell.cell_size;
  c.shell.cell_size = size_dp * c.diameter;
  c.run.steps = std::max<std::int64_t>(1, std::llround(static_cast<double>(c.run.steps) * std::sqrt(ratio)));
  c.run.output_every =
      std::max<std::int64_t>(1, std::llround(static_cast<double>(c.run.output_every) * std::sqrt(ratio)));
  return c;
}

}  // namespace tpms::config
