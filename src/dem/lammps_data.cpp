#include "dem/lammps_data.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "common/error.hpp"
#include "common/output_file.hpp"

namespace tpms::dem {

void write_lammps_data(const std::filesystem::path& path, const LammpsData& data,
                       const std::string& description) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) throw Error("cannot open '" + tmp.string() + "' for writing");
    std::fprintf(f, "LIGGGHTS data file: %s\n\n%zu atoms\n2 atom types\n\n", description.c_str(),
                 data.particles.size());
    std::fprintf(f, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms\n\n",
                 data.box_lo.x(), data.box_hi.x(), data.box_lo.y(), data.box_hi.y(),
                 data.box_lo.z(), data.box_hi.z());
    for (const ParticleInit& p : data.particles)
      std::fprintf(f, "%lld %d %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id),
                   p.frozen ? 2 : 1, 2.0 * p.radius, data.density, p.x.x(), p.x.y(), p.x.z());
    std::fprintf(f, "\nVelocities\n\n");
    for (const ParticleInit& p : data.particles) {
      const Vec3 v = p.frozen ? Vec3::Zero() : p.v, w = p.frozen ? Vec3::Zero() : p.omega;
      std::fprintf(f, "%lld %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id),
                   v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
    }
    const bool ok = std::fclose(f) == 0;
    if (!ok) throw Error("writing '" + tmp.string() + "' failed (disk full?)");
  });
}

LammpsData read_lammps_data(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open the data file '" + path.string() + "'");
  auto fail = [&](int line, const std::string& why) -> void {
    throw Error("data file '" + path.string() + "' line " + std::to_string(line) + ": " + why);
  };
  LammpsData data;
  std::string line;
  int number = 0;
  long long n_atoms = -1;
  std::map<long long, std::size_t> index;
  std::string section;
  bool density_set = false;
  std::getline(in, line);  // the first line is a comment
  ++number;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;
    if (first == "Atoms" || first == "Velocities") {
      section = first;
      continue;
    }
    if (section.empty()) {
      std::istringstream all(line);
      double a, b;
      std::string k1, k2;
      if (line.find("atoms") != std::string::npos) {
        std::istringstream(line) >> n_atoms;
      } else if (line.find("xlo") != std::string::npos) {
        all >> a >> b;
        data.box_lo.x() = a, data.box_hi.x() = b;
      } else if (line.find("ylo") != std::string::npos) {
        all >> a >> b;
        data.box_lo.y() = a, data.box_hi.y() = b;
      } else if (line.find("zlo") != std::string::npos) {
        all >> a >> b;
        data.box_lo.z() = a, data.box_hi.z() = b;
      }
      continue;
    }
    std::istringstream values(line);
    long long id;
    if (section == "Atoms") {
      int type;
      double diameter, density, x, y, z;
      if (!(values >> id >> type >> diameter >> density >> x >> y >> z))
        fail(number, "expected 'id type diameter density x y z'");
      if (type != 1 && type != 2) fail(number, "atom type must be 1 (mobile) or 2 (frozen)");
      if (density_set && density != data.density) fail(number, "all atoms must share one density");
      data.density = density;
      density_set = true;
      if (!index.emplace(id, data.particles.size()).second) fail(number, "repeated atom id");
      ParticleInit p;
      p.id = id;
      p.x = Vec3(x, y, z);
      p.radius = 0.5 * diameter;
      p.frozen = type == 2;
      data.particles.push_back(p);
    } else if (section == "Velocities") {
      double v[6];
      if (!(values >> id >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5]))
        fail(number, "expected 'id vx vy vz wx wy wz'");
      const auto it = index.find(id);
      if (it == index.end()) fail(number, "velocity for an unknown atom id");
      data.particles[it->second].v = Vec3(v[0], v[1], v[2]);
      data.particles[it->second].omega = Vec3(v[3], v[4], v[5]);
    } else {
      fail(number, "unsupported section '" + section + "'");
    }
  }
  if (n_atoms < 0) fail(number, "no 'atoms' count in the header");
  if (static_cast<long long>(data.particles.size()) != n_atoms)
    fail(number, "the header announces " + std::to_string(n_atoms) + " atoms, the file holds " +
                     std::to_string(data.particles.size()));
  return data;
}

}  // namespace tpms::dem
