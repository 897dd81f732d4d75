#pragma once
// A scene config (TOML, data/scenes/*.toml): the cell and shell, the bed, the material, the
// run and the de-powdering protocol. Every key is declared once, in config/keys.cpp: its
// table, type, unit, default, allowed range, help and command-line option; that table drives
// reading (config/read.cpp), checking (config/validate.cpp), writing (to_toml) and the
// options. Every key a run depends on is required in its table (the others have defaults);
// unknown keys are errors, so a typo never silently falls back to a default. Lengths are
// strings with a unit ("45um", "1.35mm") or bare numbers in millimetres; times are seconds.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/vec3.hpp"
#include "config/size_distribution.hpp"
#include "dem/material.hpp"
#include "dem/rotation.hpp"
#include "dem/simulation_config.hpp"
#include "dem/vibration.hpp"
#include "surface/shell_spec.hpp"

namespace tpms::config {

enum class WallKind { Particles, Sdf };
std::string wall_kind_name(WallKind kind);  // "particles" | "sdf"
WallKind parse_wall_kind(const std::string& name);
std::string side_name(surface::Region side);  // "A" | "B"
surface::Region parse_side(const std::string& name);
// How the bed is relaxed (PHYSICS.md §5.1): FIRE on a harmonic overlap energy only; or then run
// on with the run's contact law (cohesion included), periodic and without gravity; or packed
// taller, settled under gravity with that law and cut to the box.
enum class BedRelax { Fire, ContactLaw, Gravity };
std::string bed_relax_name(BedRelax relax);  // "fire" | "contact_law" | "gravity"
BedRelax parse_bed_relax(const std::string& name);

struct RunSettings {
  double time_step = dem::kDefaultTimeStep;  // Δt (s)
  std::int64_t steps = 250000;
  std::int64_t output_every = 5000;  // steps between outputs
  WallKind wall = WallKind::Particles;
  double voxel = 15e-6;             // SDF grid voxel (m), --wall sdf
  double skin = dem::kDefaultSkin;  // neighbour skin (m)
  double checkpoint_every = 600.0;  // wall-clock seconds between checkpoints
  bool stop_at_rest = true;         // end the run once it is at rest (evacuation/rest_watch.hpp)
  // Work the scene does not need, for the cost study (docs/ACCURACY.md); results unchanged.
  // The keys always_cohesion_kernel, always_rolling_kernel, list_frozen_pairs.
  dem::KernelSwitches switches;
  std::int64_t reorder_every = dem::kDefaultReorderEvery;  // rebuilds between spatial re-sorts
  dem::Precision precision = dem::Precision::Double;       // of the pair kernel (dem/precision.hpp)
  // Runs of the one scene that differ only by round-off (evacuation/realizations.hpp).
  std::int64_t realizations = 1;
};

// A tilt key as given: the time (s) and the tilt angle (degrees).
struct TiltAngle {
  double time = 0.0, degrees = 0.0;
  bool operator==(const TiltAngle&) const = default;
};

// The de-powdering protocol ([protocol], every key optional; PHYSICS.md §7): the build
// orientation, a vibration and a rotation of the part, in the part's frame (x, y, z of the
// cell). The vibration keys as given; vibration() resolves them for a run of `run_end` seconds.
struct Protocol {
  Vec3 up = Vec3::UnitZ();         // unit: the part's direction that points up; gravity is −g·up
  double frequency = 0.0;          // f₀ (Hz); 0: no vibration
  double amplitude = 0.0;          // A (m), or 0 when peak_acceleration is given instead
  double peak_acceleration = 0.0;  // A (2π f₀)² in units of g, or 0 when amplitude is given
  double sweep_to = 0.0;           // f₁ (Hz); 0: f₀, no sweep
  double start = 0.0;              // s
  double stop = 0.0;               // s; 0: the run's end
  std::optional<Vec3> direction;   // unit; none: along up

  double rotation_rate = 0.0;         // ω_s (rpm, revolutions per minute); 0: no spin
  std::optional<Vec3> rotation_axis;  // unit, fixed in the part; none: along up
  Vec3 tilt_axis = Vec3::UnitX();     // unit, fixed in the station (the part's frame at t = 0)
  std::vector<TiltAngle> tilt;        // keys (dem::Rotation); empty: no tilt

  bool vibrates() const { return frequency != 0.0; }
  bool rotates() const { return rotation_rate != 0.0 || !tilt.empty(); }
  // The dem::Vibration this asks for (inactive when it does not vibrate).
  dem::Vibration vibration(double run_end) const;
  // The dem::Rotation this asks for about `centre` (inactive when it does not rotate).
  dem::Rotation rotation(const Vec3& centre) const;
};

// A tilt schedule as text, "t:deg,t:deg,..." (seconds and degrees, e.g. "0.02:90,0.06:90").
// Throws Error naming what (e.g. "--tilt") and the text.
std::vector<TiltAngle> parse_tilt(const std::string& text, const std::string& what);
std::string tilt_text(const std::vector<TiltAngle>& tilt);  // "t:deg,t:deg", as parse_tilt reads it

// A direction: "[hkl]" with signed one-digit indices ("[001]", "[1-10]", "[-1-1-1]") or three
// numbers; the result is unit. Throws Error naming what (e.g. "protocol.up") and the text.
Vec3 parse_direction(const std::string& text, const std::string& what);
std::string direction_text(const Vec3& unit);  // "[0, 0, 1]"

struct SceneConfig {
  surface::ShellSpec shell;
  surface::Region kept_side = surface::Region::SideA;  // PHYSICS.md §5.2: below the band
  // d_p: the spheres' diameter, or with a size distribution its reference diameter (the volume
  // median, SizeDistribution::reference_diameter), the unit of every "in d_p".
  double diameter = 45e-6;
  std::optional<SizeDistribution> sizes;  // none: every sphere has diameter d_p
  double largest_diameter() const { return sizes ? sizes->d_max() : diameter; }
  // The bed's mean sphere mass (by number): a sphere of d_p, or ρ over the distribution's
  // spheres per volume of solid.
  double mean_sphere_mass() const {
    return sizes ? material.density / sizes->spheres_per_volume() : dem::sphere_mass(material.density, diameter);
  }
  double packing_fraction = 0.62;
  // `packing_fraction = "poured"`: the bed is packed at its powder's poured packing fraction
  // (PHYSICS.md §10), measured before the bed is packed (the tools' with_poured_packing), which
  // then sets packing_fraction and clears this.
  bool poured_packing = false;
  double max_overlap = 0.005;  // fraction of the smaller diameter of a pair
  BedRelax relax = BedRelax::Fire;
  double relax_time = 0.0;  // s of the contact-law relaxation, its velocities kept; 0: run to rest
  std::uint64_t seed = 1;
  bool keep_unreachable_wall = false;  // keep wall spheres no trapped sphere can reach (cost study)
  dem::Material material = dem::paper_material();
  RunSettings run;
  Protocol protocol;
};

// A setting of one key from the command line: `--set section.key=value`, or the option of a
// key (`--steps 1000`). value: TOML (a number, true/false, an array, a quoted string) or, for a
// key that takes a string, the bare text. option: what the user typed, for messages.
struct Setting {
  std::string key;  // "run.steps"
  std::string value;
  std::string option;  // "--steps", or "--set run.steps"
};
using Settings = std::vector<Setting>;
// "section.key=value" as given to --set; an unknown key is an Error naming the allowed ones.
Setting parse_set(const std::string& text);

// Throws Error naming the source, the key and what is allowed. A relative [cell] stl path is
// taken from base_dir (empty: the working directory); read_scene_config's is the file's folder.
// The settings replace the file's keys (in order) before anything is read.
SceneConfig parse_scene_config(const std::string& text, const std::string& source,
                               const std::filesystem::path& base_dir = {}, const Settings& settings = {});
SceneConfig read_scene_config(const std::filesystem::path& path, const Settings& settings = {});
// c with the settings applied, read and checked as a file would be (c's part is kept).
SceneConfig with_settings(const SceneConfig& c, const Settings& settings, const std::string& source);
// A packed scene's config with settings of its [material], [run] and [protocol]: its [cell]
// and [bed] are the bed's, and a setting of them is an Error naming the setting.
SceneConfig with_run_settings(const SceneConfig& scene, const Settings& settings, const std::string& source);
// Throws Error unless every setting is of [material], [run] or [protocol].
void check_run_settings(const Settings& settings);
// The config with every value resolved, as TOML that parse_scene_config reads back exactly.
std::string to_toml(const SceneConfig& config);
// The vibration c's protocol asks for over c's run (inactive when it does not vibrate).
dem::Vibration resolved_vibration(const SceneConfig& c);
// The rotation c's protocol asks for, about the centre of c's cell box (inactive without one).
dem::Rotation resolved_rotation(const SceneConfig& c);

// Whether a and b have the same [cell] and [bed] (one packed bed), whatever their run and
// protocol, and whatever their material unless both beds are poured (φ is then the material's).
// A poured bed and the bed packed from it (which holds the φ measured) are not: the poured one
// is resolved first (the tools' with_poured_packing).
bool same_bed(const SceneConfig& a, const SceneConfig& b);
// The config at another cell edge L' = size_dp · d_p: the same shell thickness, and steps and
// outputs scaled by √(L'/L), so the run ends and outputs at the same t* = t/√(2L/g).
SceneConfig at_size(SceneConfig c, double size_dp);

// The most spheres a bed may hold (a size distribution's fine tail can ask for more).
inline constexpr double kMaxBedSpheres = 1e8;

// Throws Error for a value out of range (also used after command-line overrides).
void validate(const SceneConfig& config);

// Throws Error where the config's box would hold more than kMaxBedSpheres spheres: checked
// before a bed is packed (packing::make_scene), not on reading a config, which the drain map
// reads at any size. The second form for a box of that volume (m³): the taller box a settled
// bed is packed in.
void check_bed_size(const SceneConfig& config);
void check_bed_size(const SceneConfig& config, double box_volume);

}  // namespace tpms::config
