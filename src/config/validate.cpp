// validate(): every key's allowed range (the key table's, for the keys that always hold a
// value), and what no single key can check: a value against another.
#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "common/units.hpp"
#include "config/keys.hpp"

namespace tpms::config {
namespace {

void validate_ranges(const SceneConfig& c) {
  for (const Key& k : keys()) {
    if (!k.has_range || !k.always) continue;
    const double v = k.get_number    ? k.get_number(c) / k.scale
                     : k.get_integer ? static_cast<double>(k.get_integer(c))
                                     : 0.0;
    if (!k.range.contains(v))
      throw Error(k.path() + " = " + k.value_text(c) + " is not allowed (allowed: " + k.range.text() + ")");
  }
}

void validate_vibration(const SceneConfig& c) {
  const Protocol& p = c.protocol;
  if (!p.vibrates()) return;
  if ((p.amplitude > 0.0) == (p.peak_acceleration > 0.0) || !std::isfinite(p.amplitude) ||
      !std::isfinite(p.peak_acceleration) || p.amplitude < 0.0 || p.peak_acceleration < 0.0)
    throw Error("protocol.vibration_amplitude = " + exact(p.amplitude) + " m, protocol.vibration_peak_acceleration = " +
                exact(p.peak_acceleration) + " g: exactly one must be given, and > 0");
  const dem::Vibration v = resolved_vibration(c);
  if (!(v.stop > v.start) || !std::isfinite(v.stop))
    throw Error("protocol.vibration_stop = " + exact(v.stop) + " s is not allowed (allowed: after vibration_start = " +
                exact(v.start) + " s" + (p.stop > 0.0 ? "" : "; unset, it is the run's end") + ")");
  try {
    dem::validate(v);
  } catch (const Error& e) {
    throw Error(std::string("protocol: ") + e.what());
  }
}

void validate_rotation(const SceneConfig& c) {
  const Protocol& p = c.protocol;
  const double run_end = static_cast<double>(c.run.steps) * c.run.time_step;
  for (std::size_t k = 0; k < p.tilt.size(); ++k) {
    const TiltAngle& key = p.tilt[k];
    if (!std::isfinite(key.time) || key.time < 0.0 || (k > 0 && !(key.time > p.tilt[k - 1].time)) || key.time > run_end)
      throw Error("protocol.tilt key " + std::to_string(k + 1) + " at " + exact(key.time) +
                  " s is not allowed (allowed: 0 s to the run's end, " + exact(run_end) +
                  " s, each later than the one before)");
    if (!std::isfinite(key.degrees) || std::abs(key.degrees) > 3600.0)
      throw Error("protocol.tilt key " + std::to_string(k + 1) + " angle " + exact(key.degrees) +
                  " degrees is not allowed (allowed: -3600 to 3600)");
  }
  if (!p.rotates()) return;
  if (any_periodic(c.shell.periodic))
    throw Error("cell.periodic = \"" + periodic_text(c.shell.periodic) +
                "\" and a rotating or tilting part ([protocol] rotation or tilt) cannot be combined: the images of a "
                "periodic lattice do not turn with it");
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
    throw Error(
        "bed.kept_side = \"B\" does not apply to a part: its powder is the space outside the solid (allowed: A)");
  dem::validate(c.material);
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(c.diameter) || c.diameter > c.shell.cell_size / 4.0)
    throw Error("bed.diameter = " + exact(c.diameter) + " m is not allowed (allowed: 0 < d_p <= L/4)");
  if (c.sizes && c.sizes->d_max() > c.shell.cell_size / 4.0)
    throw Error("bed: the largest diameter " + um_text(c.sizes->d_max()) +
                " is not allowed (allowed: up to L/4 = " + um_text(c.shell.cell_size / 4.0) + ")");
  if (c.sizes && c.diameter != c.sizes->reference_diameter())
    throw Error("bed.diameter = " + exact(c.diameter) + " m differs from the size distribution's reference diameter " +
                exact(c.sizes->reference_diameter()) + " m");
  validate_ranges(c);
  if (c.run.voxel > c.shell.thickness)
    throw Error("run.voxel = " + exact(c.run.voxel) + " m is not allowed (allowed: 0 < voxel <= shell thickness)");
  if (c.run.skin > c.diameter)
    throw Error("run.skin = " + exact(c.run.skin) + " m is not allowed (allowed: 0 < skin <= d_p)");
  if (c.relax_time > 0.0 && c.relax != BedRelax::ContactLaw)
    throw Error("bed.relax_time = " + exact(c.relax_time) + " s is not allowed with bed.relax = \"" +
                bed_relax_name(c.relax) + "\" (allowed: with relax = \"contact_law\" only)");
  const Protocol& p = c.protocol;
  if (!p.up.allFinite() || std::abs(p.up.norm() - 1.0) > 1e-12) throw Error("protocol.up must be a unit direction");
  if (c.relax == BedRelax::Gravity && (p.up.array().abs() != 1.0).all())
    throw Error("bed.relax = \"gravity\" with protocol.up = " + direction_text(p.up) +
                " is not allowed: the bed settles along an axis of its box (allowed: up along ±x, ±y or ±z)");
  for (int d = 0; d < 3; ++d)
    if (c.shell.periodic[d] && p.up[d] != 0.0)
      throw Error("cell.periodic = \"" + periodic_text(c.shell.periodic) +
                  "\" with protocol.up = " + direction_text(p.up) +
                  " is not allowed: gravity has a part along the periodic axis " + static_cast<char>('x' + d) +
                  ", down which the powder would fall for ever (allowed: periodic axes across gravity)");
  validate_vibration(c);
  validate_rotation(c);
}

// A rough count (the box, φ of it solid) keeps a far-reaching distribution or a large part from
// asking for more spheres than any machine holds.
void check_bed_size(const SceneConfig& c) { check_bed_size(c, surface::clip_box(c.shell).volume()); }

void check_bed_size(const SceneConfig& c, double box) {
  const double per_volume =
      c.sizes ? c.sizes->spheres_per_volume() : 6.0 / (std::numbers::pi * c.diameter * c.diameter * c.diameter);
  const double count = c.packing_fraction * box * per_volume;
  if (count > kMaxBedSpheres)
    throw Error("bed: the box holds about " + exact(std::round(count / 1e6)) + " million spheres (allowed: up to " +
                exact(kMaxBedSpheres / 1e6) + " million for a bed; the drain map takes any size): " +
                (c.sizes ? "raise d_min or use a smaller box" : "use larger spheres or a smaller box"));
}

}  // namespace tpms::config
