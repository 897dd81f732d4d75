#include "liggghts/export.hpp"

#include <sstream>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "common/output_file.hpp"
#include "dem/simulation_config.hpp"
#include "liggghts/data_file.hpp"

namespace tpms::liggghts {
void check_exportable(const packing::SceneConfig& c) {
  if (c.protocol.vibrates())
    throw Error("export --liggghts does not write a vibrated part yet ([protocol] vibration_*, --vibration-*); "
                "the build orientation (up) it does");
  if (c.protocol.rotates())
    throw Error("export --liggghts does not write a rotating part ([protocol] rotation_rate / tilt, --rotation-rate, "
                "--tilt): LIGGGHTS would need every wall sphere moved by fix move rotate about a moving axis");
}

void export_liggghts(const packing::Scene& scene, const packing::SceneConfig& c,
                     const std::filesystem::path& dir) {
  check_exportable(c);
  const surface::Box cube = surface::clip_box(c.shell);
  liggghts::LammpsData data;
  data.density = c.material.density;
  data.box_lo = cube.lo;
  data.box_hi = cube.hi;
  for (std::size_t i = 0; i < scene.x.size(); ++i) {
    dem::ParticleInit p{scene.id[i], scene.x[i], scene.radius[i], scene.role[i] == packing::Role::Wall};
    if (!scene.v.empty()) p.v = scene.v[i], p.omega = scene.omega[i];
    data.particles.push_back(p);
  }
  const std::string what = surface::describe(c.shell) + ", kept side " + packing::side_name(c.kept_side);
  write_lammps_data(dir / "data.liggghts", data, what, kStudyTypes);

  const dem::Material& m = c.material;
  const auto pair = [](double v) {  // a per-type-pair table of 2 types, all equal
    const std::string x = exact(v);
    return "peratomtypepair 2 " + x + " " + x + " " + x + " " + x;
  };
  const auto both = [](double v) { return exact(v) + " " + exact(v); };  // per atom type
  std::ostringstream s;
  s << "# The paper's in.evacuate for: " << what << "\n"
    << "# Written by tpms_dem export --liggghts; run with: liggghts -in in.evacuate\n"
    << "atom_style granular\natom_modify map array\n"
    << "# The cube's faces are open: a particle whose centre leaves it is lost for good.\n"
    << "boundary f f f\nnewton off\ncommunicate single vel yes\n"
    << "# SI units; E below 5 MPa needs soft_particles (the paper used units micro instead).\n"
    << "units si\nsoft_particles yes\n"
    << "read_data data.liggghts\n"
    << "neighbor " << exact(c.run.skin) << " bin\n"
    << "# A contact distance factor above 1 makes LIGGGHTS 3.8.0 clear the tangential history when a\n"
    << "# contact opens (docs/PHYSICS.md section 2.3), as tpms_dem does; with 1.0 it keeps it until the\n"
    << "# next rebuild.\n"
    << "neigh_modify delay 0 contact_distance_factor 1.1\n"
    << "fix m1 all property/global youngsModulus peratomtype " << both(m.youngs_modulus) << "\n"
    << "fix m2 all property/global poissonsRatio peratomtype " << both(m.poisson_ratio) << "\n"
    << "fix m3 all property/global coefficientRestitution " << pair(m.restitution) << "\n"
    << "fix m4 all property/global coefficientFriction " << pair(m.friction) << "\n";
  std::string model = "pair_style gran model hertz tangential history";
  if (m.cohesion_energy_density > 0.0) {
    s << "fix m5 all property/global cohesionEnergyDensity " << pair(m.cohesion_energy_density) << "\n";
    // tangential_reduce on: the Coulomb cap sees the cohesive force too (the net cap).
    model += " cohesion sjkr";
    if (m.coulomb_cap == dem::CoulombCap::Net) model += " tangential_reduce on";
  }
  if (m.rolling_friction > 0.0) {
    s << "fix m6 all property/global coefficientRollingFriction " << pair(m.rolling_friction) << "\n";
    model += " rolling_friction cdt";
  }
  s << model << "\npair_coeff * *\n"
    << "timestep " << exact(c.run.time_step) << "\n"
    << "fix gravi all gravity " << exact(dem::kGravity) << " vector " << exact(0.0 - c.protocol.up.x()) << " "
    << exact(0.0 - c.protocol.up.y()) << " " << exact(0.0 - c.protocol.up.z()) << "\n"
    << "group wall type " << kStudyTypes.frozen << "\ngroup powder type " << kStudyTypes.mobile << "\n"
    << "fix freeze wall freeze\nfix integr powder nve/sphere\n"
    << "variable s equal step\nvariable n equal count(powder)\n"
    << "fix retention all print " << c.run.output_every << " \"${s} ${n}\" file retention_liggghts.txt screen no\n"
    << "thermo " << c.run.output_every << "\nthermo_style custom step atoms ke cpu\n"
    << "thermo_modify lost ignore norm no\n"
    << "run " << c.run.steps << "\n";
  const std::string script = s.str();
  write_text_atomically(dir / "in.evacuate", script);
}

}  // namespace tpms::liggghts
