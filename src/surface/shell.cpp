#include "surface/shell.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/named_values.hpp"
#include "surface/level_set_distance.hpp"

namespace tpms::surface {

namespace {
constexpr std::array<NamedValue<ShellKind>, 2> kShellKinds = {
    {{ShellKind::LevelSet, "levelset"}, {ShellKind::Distance, "distance"}}};
}  // namespace

std::string_view shell_kind_name(ShellKind kind) { return name_of(kShellKinds, kind); }
ShellKind parse_shell_kind(const std::string& name) { return value_named(kShellKinds, name, "shell kind"); }

Shell Shell::level_set(const Tpms& tpms, double c2, double c3, double nominal_thickness) {
  if (!(c2 * c3 < 0.0) || !std::isfinite(c2) || !std::isfinite(c3)) {
    throw Error("level-set band needs C2 and C3 of opposite signs, got C2 = " + std::to_string(c2) +
                ", C3 = " + std::to_string(c3));
  }
  return Shell(tpms, ShellKind::LevelSet, c2, c3, nominal_thickness);
}

Shell Shell::distance(const Tpms& tpms, double thickness) {
  if (!(thickness > 0.0) || !std::isfinite(thickness)) {
    throw Error("shell thickness must be positive, got " + std::to_string(thickness) + " m");
  }
  return Shell(tpms, ShellKind::Distance, 0.0, 0.0, thickness);
}

double Shell::wall_field(const Vec3& x, Hint* hint) const { return field(x, nullptr, hint); }

double Shell::wall_field(const Vec3& x, Vec3& gradient, Hint* hint) const { return field(x, &gradient, hint); }

double Shell::field(const Vec3& x, Vec3* gradient, Hint* hint) const {
  if (kind_ == ShellKind::LevelSet) {
    // Scaled by 1/max|∇f| so that |g| is a lower bound on the distance to the band's edge.
    Vec3 g;
    const double f = tpms_.value_and_gradient(x, g);
    const double below = std::min(c2_, c3_) - f, above = f - std::max(c2_, c3_);
    if (gradient) *gradient = (above > below ? g : Vec3(-g)) / tpms_.lipschitz();
    return std::max(below, above) / tpms_.lipschitz();
  }
  const double half = 0.5 * thickness_;
  const Vec3* start = hint && hint->valid ? &hint->foot : nullptr;
  const LevelSetDistance d = distance_to_level_set(tpms_, 0.0, x, thickness_, start);
  if (hint && d.exact) *hint = {d.foot, true};
  if (gradient) {
    const Vec3 away = x - d.foot;
    if (d.exact && away.norm() > 0.0) {
      *gradient = away.normalized();
    } else {  // far from the surface (or on it): the direction of steepest |f|
      Vec3 g;
      const double f = tpms_.value_and_gradient(x, g);
      *gradient = (f < 0.0 ? Vec3(-g) : g).normalized();
    }
  }
  return std::abs(d.distance) - half;
}

Region Shell::classify(const Vec3& x) const {
  if (wall_field(x) < 0.0) return Region::Wall;
  return tpms_.value(x) < 0.0 ? Region::SideA : Region::SideB;
}

double Shell::side_distance(const Vec3& x, Region side, double cutoff) const {
  if (side == Region::Wall) throw Error("side_distance: the wall is not a side");
  const double sign = side == Region::SideA ? 1.0 : -1.0;  // side A lies where f is low
  if (kind_ == ShellKind::LevelSet) {
    const double face = side == Region::SideA ? std::min(c2_, c3_) : std::max(c2_, c3_);
    return std::max(0.0, sign * distance_to_level_set(tpms_, face, x, cutoff).distance);
  }
  // The side's face is the offset surface at −t/2 (side A) or +t/2 (side B) of {f = 0}.
  const double half = 0.5 * thickness_;
  const LevelSetDistance d = distance_to_level_set(tpms_, 0.0, x, cutoff + half);
  return std::max(0.0, sign * d.distance + half);
}

}  // namespace tpms::surface
