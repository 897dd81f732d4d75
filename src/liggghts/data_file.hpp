#pragma once
// LAMMPS/LIGGGHTS data files (atom_style granular, also called sphere): the fixed scenes both
// this engine and LIGGGHTS read in the benchmark and the LIGGGHTS comparison tests, the files
// `tpms_dem export --liggghts` writes and those `tpms_dem import --liggghts` reads. Written in
// SI with 17 significant digits; read in SI or LIGGGHTS `units micro`, always returned in SI.
//
// Which atom type is which is a parameter. The engine's test files use type 1 mobile, type 2
// frozen (the defaults below); the source study's files and `tpms_dem export` use type 1 for
// the frozen wall particles and type 2 for the mobile powder.
#include <filesystem>
#include <string>
#include <vector>

#include "common/vec3.hpp"
#include "dem/particles.hpp"

namespace tpms::liggghts {

// LIGGGHTS `units si`, or `units micro`: lengths in µm, masses in pg, times in µs, so density
// in pg/µm³ (= 1000 kg/m³), velocity in µm/µs (= 1 m/s), angular velocity in rad/µs.
enum class LammpsUnits { Si, Micro };
std::string lammps_units_name(LammpsUnits units);         // "si" | "micro"
LammpsUnits parse_lammps_units(const std::string& name);  // throws Error on anything else

struct LammpsData {
  std::string title;                                  // the first line, which LIGGGHTS skips
  std::vector<dem::ParticleInit> particles;           // SI; in the file's order
  double density = 0.0;                               // one density for all particles (kg/m³)
  Vec3 box_lo = Vec3::Zero(), box_hi = Vec3::Zero();  // (m)
  // Filled by the reader:
  int atom_types = 0;           // the header's "N atom types"
  std::vector<int> type;        // each particle's atom type
  std::vector<int> line;        // the line each particle was read from (1-based)
  bool has_velocities = false;  // the file had a Velocities section
};

struct LammpsWriteTypes {
  int mobile = 1;
  int frozen = 2;
};

struct LammpsReadOptions {
  LammpsUnits units = LammpsUnits::Si;
  std::vector<int> frozen_types{2};
  std::vector<int> mobile_types{1};  // empty: every type of the file that is not frozen
};

void write_lammps_data(const std::filesystem::path& path, const LammpsData& data, const std::string& description,
                       const LammpsWriteTypes& types = {});

// Reads the header ("N atoms", "N atom types", "lo hi xlo xhi", "ylo yhi", "zlo zhi"), then
// the Atoms section (`id type diameter density x y z`, optionally followed by three image
// flags, which are read and ignored: positions are taken as written, inside the box) and the
// Velocities section if there is one (`id vx vy vz wx wy wz`). The first line is a title;
// '#' starts a comment anywhere and blank lines are skipped anywhere. Throws Error naming the
// file and line on anything it does not understand: a missing header count or box side,
// unknown header lines or sections, a wrong column count, an unparsable number, a repeated or
// unknown atom id, an atom type outside 1..N or neither frozen nor mobile, an atom outside the
// box, two densities, or a section whose line count is not the header's atom count.
LammpsData read_lammps_data(const std::filesystem::path& path, const LammpsReadOptions& options = {});

}  // namespace tpms::liggghts
