#include "liggghts/export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "common/output_file.hpp"
#include "dem/simulation_config.hpp"
#include "evacuation/evacuation_setup.hpp"
#include "evacuation/realizations.hpp"
#include "evacuation/scales.hpp"
#include "liggghts/data_file.hpp"
#include "surface/stl.hpp"

namespace tpms::liggghts {
namespace {
// The dumps import-run reads (run_import.hpp): the powder at every output, and at the paper's
// six times the powder again and every touching pair with its force and overlap.
void write_dumps(std::ostringstream& s, const config::SceneConfig& c) {
  const evacuation::Scales scales{c.shell.cell_size, dem::kGravity};
  // The next paper-time step after the current one (a dump's "every" variable must be later
  // than the step it is evaluated at; after the last one, past the run's end).
  std::string next;
  std::int64_t previous = -1;
  for (double t : evacuation::kPaperTimes) {
    const std::int64_t k = std::llround(t * scales.time() / c.run.time_step);
    next += "(step>=" + std::to_string(previous) + ")*(step<" + std::to_string(k) + ")*" + std::to_string(k) + "+";
    previous = k;
  }
  next += "(step>=" + std::to_string(previous) + ")*(step+" + std::to_string(c.run.steps + 1) + ")";
  // Ten significant digits: 0.1 nm on a mm cell, and a dump a third smaller than with 17.
  std::string atoms_format = "%d", pair_format;
  for (int k = 0; k < 10; ++k) atoms_format += " %.10g";
  for (int k = 0; k < 7; ++k) pair_format += (k ? " " : "") + std::string("%.10g");
  s << "# For tpms_dem import-run: the powder at every output, and at the paper's six times the powder\n"
    << "# and every touching pair (ids, force on the first, overlap), in post/.\n"
    << "dump powder powder custom " << c.run.output_every << " " << kPowderDump
    << " id x y z vx vy vz omegax omegay omegaz radius\n"
    << "dump_modify powder sort id format \"" << atoms_format << "\"\n"
    << "variable paper equal " << next << "\n"
    << "dump paper powder custom " << c.run.output_every << " " << kPaperDump
    << " id x y z vx vy vz omegax omegay omegaz radius\n"
    << "dump_modify paper every v_paper sort id format \"" << atoms_format << "\"\n"
    << "compute pairs all pair/gran/local id force delta\n"
    << "dump contacts all local " << c.run.output_every << " " << kContactDump;
  for (int k = 1; k <= 7; ++k) s << " c_pairs[" << k << "]";
  s << "\ndump_modify contacts every v_paper format \"" << pair_format << "\"\n";
  if (c.run.wall != config::WallKind::Sdf) return;
  // Mesh-wall contacts: contact point, centre, (mesh, triangle, atom id), force, overlap.
  std::string wall_format;
  for (int k = 0; k < 13; ++k) wall_format += (k ? " " : "") + std::string("%.10g");
  s << "compute wall_pairs all wall/gran/local pos id force delta\n"
    << "dump wall_contacts all local " << c.run.output_every << " " << kWallContactDump;
  for (int k = 1; k <= 13; ++k) s << " c_wall_pairs[" << k << "]";
  s << "\ndump_modify wall_contacts every v_paper format \"" << wall_format << "\"\n";
}

// What else the case directory holds: the resolved config, what import-run needs of the scene
// (case_info.txt), the post/ directory the dumps go to, a run script for N MPI processes, and a
// Slurm batch template.
void write_case(const packing::Scene& scene, const config::SceneConfig& c, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir / "post");
  config::SceneConfig written = c;
  if (c.shell.part) {
    // A part travels with its case (to a cluster and back): a copy of its STL, named in the
    // config relative to the case's folder.
    const std::filesystem::path copy = dir / kPartStl;
    std::filesystem::copy_file(c.shell.part->source, copy, std::filesystem::copy_options::overwrite_existing);
    auto part = std::make_shared<surface::Part>(*c.shell.part);
    part->source = kPartStl;
    written.shell.part = part;
  }
  write_text_atomically(dir / "config.toml",
                        "# the case's scene config (overrides applied), written by tpms_dem "
                        "export --liggghts\n" +
                            config::to_toml(written));
  std::string wall = std::to_string(scene.counts.wall) + " frozen wall particles";
  if (c.run.wall == config::WallKind::Sdf) {
    const surface::SdfGrid grid = *evacuation::shell_sdf_grid(c, scene.c2, scene.c3);
    const surface::TriangleMesh mesh = grid.isosurface(-0.5 * c.largest_diameter());
    surface::write_binary_stl(dir / kWallMesh, mesh, "tpms_dem: the SDF wall's contact surface (shell shrunk by R)");
    wall = "mesh wall " + std::string(kWallMesh) + ": " + std::to_string(mesh.triangles.size()) +
           " triangles, the SDF grid (voxel " + exact(1e6 * grid.voxel_size()) + " um) at distance -R";
  }
  write_text_atomically(dir / kCaseInfo, "levels " + exact(scene.c2) + " " + exact(scene.c3) + "\nwall " + wall + "\n");
  write_text_atomically(
      dir / "run.sh",
      "#!/bin/sh\n"
      "# Runs this case in LIGGGHTS 3.8.0 on NP MPI processes (default 1):  ./run.sh [NP]\n"
      "# then reads it back with:  tpms_dem import-run --liggghts . --out RUN_DIR\n"
      "# MPIRUN (default mpirun) launches the processes, e.g. MPIRUN=\"mpirun --oversubscribe\".\n"
      "set -e\ncd \"$(dirname \"$0\")\"\nnp=${1:-1}\n"
      "case $np in ''|*[!0-9]*|0) echo \"run.sh: NP '$np' is not allowed (allowed: an integer >= 1)\" >&2; "
      "exit 2 ;; esac\n"
      "mkdir -p post\n"
      "if [ \"$np\" -eq 1 ]; then exec liggghts -in in.evacuate -log log.liggghts\n"
      "else exec ${MPIRUN:-mpirun} -np \"$np\" liggghts -in in.evacuate -log log.liggghts; fi\n");
  write_text_atomically(dir / "slurm.sh",
                        "#!/bin/bash\n"
                        "# A Slurm batch template for this case: set the tasks and time for your cluster, then\n"
                        "#   sbatch slurm.sh        (from this directory)\n"
                        "# and, once it has finished:  tpms_dem import-run --liggghts . --out RUN_DIR\n"
                        "#SBATCH --job-name=tpms_evacuate\n#SBATCH --ntasks=16\n#SBATCH --time=24:00:00\n"
                        "#SBATCH --output=slurm-%j.out\n"
                        "set -e\ncd \"${SLURM_SUBMIT_DIR:-.}\"\nmkdir -p post\n"
                        "srun liggghts -in in.evacuate -log log.liggghts\n");
  for (const char* script : {"run.sh", "slurm.sh"})
    std::filesystem::permissions(
        dir / script,
        std::filesystem::perms::owner_exec | std::filesystem::perms::group_exec | std::filesystem::perms::others_exec,
        std::filesystem::perm_options::add);
}

// LIGGGHTS' fix mesh/surface curvature (degrees) for the SDF wall's mesh: above the largest
// angle between neighbouring facets of the dual-contoured surface away from the cube's faces
// (under 10 degrees on the test cell), below the shell's cut edges at the faces.
constexpr int kMeshCurvatureDegrees = 15;

// The largest divisor of n that is at most most.
std::int64_t divisor_up_to(std::int64_t n, std::int64_t most) {
  for (std::int64_t d = std::min(n, most); d > 1; --d)
    if (n % d == 0) return d;
  return 1;
}
}  // namespace

void check_exportable(const config::SceneConfig& c) {
  if (c.run.wall == config::WallKind::Sdf && c.protocol.vibrates())
    throw Error(
        "export --liggghts does not write a vibrated SDF wall (--wall sdf with a vibration): it writes the "
        "vibrated frozen-particle wall (--wall particles)");
  if (c.run.wall == config::WallKind::Sdf && any_periodic(c.shell.periodic))
    throw Error("export --liggghts does not write a periodic SDF wall (--wall sdf with cell.periodic = \"" +
                periodic_text(c.shell.periodic) +
                "\"): a LIGGGHTS mesh wall does not repeat across periodic faces; it writes the periodic "
                "frozen-particle wall (--wall particles)");
  if (c.protocol.rotates())
    throw Error(
        "export --liggghts does not write a rotating part ([protocol] rotation_rate / tilt, --rotation-rate, "
        "--tilt): LIGGGHTS would need every wall sphere moved by fix move rotate about a moving axis");
}

namespace {

// One case: one realization's, or the one run's.
void export_case(const packing::Scene& scene, const config::SceneConfig& c, const std::filesystem::path& dir) {
  const surface::Box cube = surface::clip_box(c.shell);
  const dem::Vibration vib = config::resolved_vibration(c);
  liggghts::LammpsData data;
  data.density = c.material.density;
  // A vibrated cube moves up to 2A along ê: LIGGGHTS' box holds its whole stroke, and the
  // powder that leaves the moving cube is deleted by the script instead of by the box.
  // Along a periodic axis the box is the period, and the cube has no faces there.
  const double margin = vib.active() ? 2.0 * vib.amplitude + c.largest_diameter() : 0.0;
  const std::array<bool, 3>& periodic = c.shell.periodic;
  for (int d = 0; d < 3; ++d) {
    data.box_lo[d] = periodic[d] ? cube.lo[d] : cube.lo[d] - margin;
    data.box_hi[d] = periodic[d] ? cube.hi[d] : cube.hi[d] + margin;
  }
  const bool mesh_wall = c.run.wall == config::WallKind::Sdf;
  for (std::size_t i = 0; i < scene.x.size(); ++i) {
    const bool wall = scene.role[i] == packing::Role::Wall;
    if (wall && mesh_wall) continue;
    dem::ParticleInit p{scene.id[i], scene.x[i], scene.radius[i], wall};
    if (!scene.v.empty()) p.v = scene.v[i], p.omega = scene.omega[i];
    data.particles.push_back(p);
  }
  const std::string what = surface::describe(c.shell) + ", kept side " + config::side_name(c.kept_side);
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
    << "# The cube's faces are open: a particle whose centre leaves it is lost for good"
    << (any_periodic(periodic) ? "; along a periodic axis (p) it comes back through the opposite face" : "")
    << ".\nboundary";
  for (int d = 0; d < 3; ++d) s << (periodic[d] ? " p" : " f");
  s << "\nnewton off\ncommunicate single vel yes\n"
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
  s << model << "\npair_coeff * *\n";
  if (mesh_wall) {
    // The SDF wall's contact surface, the shell shrunk by R (PHYSICS.md §5.4), as a mesh wall
    // of the wall's material (atom type 1) with the same contact law (PHYSICS.md §2.7).
    s << "# The SDF wall as a mesh: the surface a sphere's surface touches, the shell shrunk by R (tpms_dem's\n"
      << "# grid at distance -R); a sphere touches it when its centre is within R of it, as on the SDF wall.\n"
      << "# curvature " << kMeshCurvatureDegrees << ": the edges between facets that meet at less than "
      << kMeshCurvatureDegrees << " degrees\n"
      << "# are not contacts of their own (the default, 0.26 degrees, makes a sphere on this finely faceted\n"
      << "# smooth surface touch several facets at once: several springs, dampers and cohesion areas for\n"
      << "# one contact); curvature_tolerant: its slivers (angles under that) are not an error.\n"
      << "fix shell all mesh/surface file " << kWallMesh << " type " << kStudyTypes.frozen << " scale 0.001 curvature "
      << kMeshCurvatureDegrees << " curvature_tolerant yes\n"
      << "fix walls all wall/gran " << model.substr(std::string("pair_style gran ").size())
      << " mesh n_meshes 1 meshes shell\n";
  }
  s << "timestep " << exact(c.run.time_step) << "\n"
    << "fix gravi all gravity " << exact(dem::kGravity) << " vector " << exact(0.0 - c.protocol.up.x()) << " "
    << exact(0.0 - c.protocol.up.y()) << " " << exact(0.0 - c.protocol.up.z()) << "\n"
    << "group wall type " << kStudyTypes.frozen << "\ngroup powder type " << kStudyTypes.mobile << "\n"
    << (mesh_wall ? "" : "fix freeze wall freeze\n") << "fix integr powder nve/sphere\n";
  write_dumps(s, c);
  s << "variable s equal step\n";
  if (!vib.active()) {
    s << "variable n equal count(powder)\n"
      << "fix retention all print " << c.run.output_every << " \"${s} ${n}\" file retention_liggghts.txt screen no\n"
      << "thermo " << c.run.output_every << "\nthermo_style custom step atoms ke cpu\n"
      << "thermo_modify lost ignore norm no\n"
      << "run " << c.run.steps << "\n";
  } else {
    // The part's stroke u = A (1 − cos φ) ê, φ = 2π (f₀τ + ½kτ²), τ = t − t₀, on [t₀, t_end]
    // (docs/PHYSICS.md section 7), and its velocity u̇ = A φ̇ sin φ ê: the wall spheres follow it
    // (fix move variable), and the cube, the removal box, moves with them. fix move sets the
    // wall's position at the step's time t and its velocity, which the contact law reads, at
    // t − Δt/2: the powder's velocities it reads are half-step ones (velocity Verlet), so the
    // relative velocity at a wall contact is the one tpms_dem has in the part's frame. With
    // u̇(t) instead it would be off by Δt/2·ü (PHYSICS.md section 7).
    const double k = vib.sweep_rate();
    const auto component = [&](const char* name, const std::string& of, double e) {
      s << "variable " << name << " equal " << exact(e) << "*v_" << of << "\n";
    };
    const auto stroke = [&](const std::string& at, const std::string& tag) {
      s << "variable on" << tag << " equal (" << at << ">=" << exact(vib.start) << ")*(" << at
        << "<=" << exact(vib.end()) << ")\n"
        << "variable tau" << tag << " equal (" << at << "-" << exact(vib.start) << ")*v_on" << tag << "\n"
        << "variable ph" << tag << " equal 2*PI*(" << exact(vib.frequency) << "*v_tau" << tag << "+" << exact(0.5 * k)
        << "*v_tau" << tag << "*v_tau" << tag << ")\n";
    };
    s << "# The part vibrates (docs/PHYSICS.md section 7): the wall spheres follow its stroke, and the\n"
      << "# powder that leaves the moving cube is deleted every few steps and not counted before.\n"
      << "# The wall's velocity is taken half a step back, as the powder's velocities are.\n";
    stroke("step*" + exact(c.run.time_step), "");
    stroke("(step-0.5)*" + exact(c.run.time_step), "h");
    s << "variable u equal " << exact(vib.amplitude) << "*(1-cos(v_ph))*v_on\n"
      << "variable du equal " << exact(vib.amplitude) << "*2*PI*(" << exact(vib.frequency) << "+" << exact(k)
      << "*v_tauh)*sin(v_phh)*v_onh\n";
    component("ux", "u", vib.direction.x());
    component("uy", "u", vib.direction.y());
    component("uz", "u", vib.direction.z());
    component("wx", "du", vib.direction.x());
    component("wy", "du", vib.direction.y());
    component("wz", "du", vib.direction.z());
    const auto block = [&] {  // without bounds (INF) along a periodic axis
      std::string b;
      for (int d = 0; d < 3; ++d)
        b += (d ? " " : "") + (periodic[d] ? std::string("INF INF") : exact(cube.lo[d]) + " " + exact(cube.hi[d]));
      return b;
    };
    const std::int64_t segment = divisor_up_to(c.run.output_every, 200);
    s << "fix shake wall move variable v_ux v_uy v_uz v_wx v_wy v_wz\n"
      << "region cube block " << block() << " move v_ux v_uy v_uz units box\n"
      << "region outside block " << block() << " side out move v_ux v_uy v_uz units box\n"
      << "variable n equal count(powder,cube)\n"
      << "fix retention all print " << c.run.output_every << " \"${s} ${n}\" file retention_liggghts.txt screen no\n"
      << "thermo " << c.run.output_every << "\nthermo_style custom step atoms ke cpu\n"
      << "thermo_modify lost ignore norm no\n"
      << "# A run's set-up evaluates the forces anew (with full-step velocities): only a segment after a\n"
      << "# deletion needs it.\n"
      << "variable gone equal count(powder,outside)\n"
      << "run 0\n"
      << "variable k loop " << c.run.steps / segment << "\n"
      << "label segment\n"
      << "if \"${gone} > 0\" then \"delete_atoms region outside compress no\" \"run " << segment << "\" else \"run "
      << segment << " pre no post no\"\n"
      << "next k\njump SELF segment\n";
    if (c.run.steps % segment) s << "run " << c.run.steps % segment << "\n";
  }
  const std::string script = s.str();
  write_text_atomically(dir / "in.evacuate", script);
  write_case(scene, c, dir);
}

// The ensemble's run.sh: each realization's run.sh on NP processes, JOBS at once, its output in
// its run.log.
void write_ensemble_run_script(const std::filesystem::path& dir, std::int64_t n) {
  std::string cases;
  for (std::int64_t i = 1; i <= n; ++i)
    cases += " " + evacuation::realization_dir(".", static_cast<int>(i)).filename().string();
  write_text_atomically(
      dir / "run.sh",
      "#!/bin/sh\n"
      "# Runs the " +
          std::to_string(n) +
          " realizations of this case (realization_<i>/, time steps 1e-7 apart, PHYSICS.md 11) in LIGGGHTS\n"
          "# 3.8.0, each on NP MPI processes (default 1), JOBS (default 1) of them at once, each one's output\n"
          "# in its run.log:  ./run.sh [NP]\n"
          "# then reads them back as one ensemble with:  tpms_dem import-run --liggghts . --out RUN_DIR\n"
          "set -e\ncd \"$(dirname \"$0\")\"\nnp=${1:-1}\njobs=${JOBS:-1}\n"
          "case $np in ''|*[!0-9]*|0*) echo \"run.sh: NP '$np' is not allowed (allowed: an integer >= 1)\" >&2; "
          "exit 2 ;; esac\n"
          "case $jobs in ''|*[!0-9]*|0*) echo \"run.sh: JOBS '$jobs' is not allowed (allowed: an integer >= 1)\" >&2; "
          "exit 2 ;; esac\n"
          "printf '%s\\n'" +
          cases +
          " | xargs -P \"$jobs\" -I{} sh -c '\"$1\"/run.sh \"$2\" > \"$1\"/run.log 2>&1 || "
          "{ echo \"run.sh: $1 failed (see $1/run.log)\" >&2; exit 1; }' sh {} \"$np\"\n");
  std::filesystem::permissions(
      dir / "run.sh",
      std::filesystem::perms::owner_exec | std::filesystem::perms::group_exec | std::filesystem::perms::others_exec,
      std::filesystem::perm_options::add);
}

}  // namespace

void export_liggghts(const packing::Scene& scene, const config::SceneConfig& c, const std::filesystem::path& dir) {
  check_exportable(c);
  if (c.run.realizations == 1) return export_case(scene, c, dir);
  for (int i = 1; i <= c.run.realizations; ++i) {
    const std::filesystem::path d = evacuation::realization_dir(dir, i);
    std::filesystem::create_directories(d);
    export_case(scene, evacuation::realization_config(c, i), d);
  }
  write_text_atomically(dir / "config.toml",
                        "# the ensemble's scene config (overrides applied), written by tpms_dem export --liggghts; "
                        "each realization_<i>/ is a case\n" +
                            config::to_toml(c));
  write_ensemble_run_script(dir, c.run.realizations);
}

}  // namespace tpms::liggghts
