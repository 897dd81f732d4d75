#pragma once
// LAMMPS/LIGGGHTS data files (atom_style granular): the fixed scenes both this engine and
// LIGGGHTS read in the benchmark and the LIGGGHTS comparison tests. Type 1 is mobile, type 2
// frozen (wall particles); lengths in m, density in kg/m³, written with 17 digits.
#include <filesystem>
#include <string>
#include <vector>

#include "common/vec3.hpp"
#include "dem/particles.hpp"

namespace tpms::dem {

struct LammpsData {
  std::vector<ParticleInit> particles;
  double density = 0.0;  // one density for all particles
  Vec3 box_lo = Vec3::Zero(), box_hi = Vec3::Zero();
};

void write_lammps_data(const std::filesystem::path& path, const LammpsData& data,
                       const std::string& description);
// Throws Error naming the file and line on anything it does not understand.
LammpsData read_lammps_data(const std::filesystem::path& path);

}  // namespace tpms::dem
