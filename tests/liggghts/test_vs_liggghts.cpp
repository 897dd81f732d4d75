// The engine against LIGGGHTS 3.8.0 run on the same input. These tests fail,
// not skip, when LIGGGHTS cannot be run: install the Debian package 'liggghts'.
//
// LIGGGHTS runs here use `neigh_modify contact_distance_factor 1.1`: with its default (1.0)
// LIGGGHTS 3.8.0 keeps the tangential history of a pair that has separated until the next
// neighbour rebuild, so a pair that touches again before that rebuild resumes with a stale
// spring, and the result depends on when rebuilds happen. PHYSICS.md §2 clears the history when the
// contact opens, which is what LIGGGHTS does with the factor above 1 (its surfacesClose hook
// then runs). HistoryIsClearedWhenAContactOpens below shows both.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "dem/contact_law.hpp"
#include "dem/simulation.hpp"
#include "dem_test_support.hpp"
#include "liggghts/data_file.hpp"

namespace tpms::dem::test {
namespace {

using liggghts::LammpsData;
using liggghts::read_lammps_data;
using liggghts::write_lammps_data;

constexpr double kD = 2 * kRadius;

// The header of every LIGGGHTS input here: the paper's material for atom types 1 (mobile)
// and 2 (frozen), SI units with E below 5 MPa allowed. The net Coulomb cap is LIGGGHTS'
// `cohesion sjkr tangential_reduce on`.
std::string liggghts_material(double kc, CoulombCap cap = CoulombCap::Repulsive) {
  std::ostringstream s;
  s << "fix m1 all property/global youngsModulus peratomtype 2.11e6 2.11e6\n"
       "fix m2 all property/global poissonsRatio peratomtype 0.3 0.3\n"
       "fix m3 all property/global coefficientRestitution peratomtypepair 2 0.64 0.64 0.64 0.64\n"
       "fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5\n";
  if (kc > 0)
    s << "fix m5 all property/global cohesionEnergyDensity peratomtypepair 2 " << kc << " " << kc << " " << kc << " "
      << kc << "\n"
      << "pair_style gran model hertz tangential history cohesion sjkr"
      << (cap == CoulombCap::Net ? " tangential_reduce on" : "") << "\n";
  else s << "pair_style gran model hertz tangential history\n";
  s << "pair_coeff * *\ntimestep 1e-6\n";
  return s.str();
}

const char* kLiggghtsHeader =
    "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
    "communicate single vel yes\nunits si\nsoft_particles yes\n";

struct DumpAtom {
  Vec3 x, v, f;
};
// The frames of a `dump custom ... id x y z vx vy vz fx fy fz`, by step then id.
std::map<long long, std::map<long long, DumpAtom>> read_dump(const std::filesystem::path& path) {
  std::map<long long, std::map<long long, DumpAtom>> frames;
  std::ifstream in(path);
  std::string line;
  long long step = -1;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      std::getline(in, line);
      step = std::stoll(line);
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      continue;
    } else if (line.rfind("ITEM:", 0) == 0) {
      std::getline(in, line);  // the value line of NUMBER OF ATOMS
      if (line.find(' ') != std::string::npos) std::getline(in, line), std::getline(in, line);
    } else if (step >= 0) {
      std::istringstream w(line);
      long long id;
      DumpAtom a;
      if (w >> id >> a.x.x() >> a.x.y() >> a.x.z() >> a.v.x() >> a.v.y() >> a.v.z() >> a.f.x() >> a.f.y() >> a.f.z())
        frames[step][id] = a;
    }
  }
  return frames;
}

const char* kDumpColumns = "id x y z vx vy vz fx fy fz";
const char* kDumpFormat = "\"%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\"";

// A loaded cohesive pair held at a fixed overlap of 0.5 µm while one sphere slides past the
// other at 1 cm/s (neither is integrated): the tangential force saturates at the cap. The
// engine's force after 2000 steps with the law of one cap, in double or, T = FloatLanes,
// in the float lanes of mixed precision (every lane the same contact, its geometry formed
// in double as the kernel forms it).
template <class Cohesion, class T = double>
Vec3 sliding_cohesive_pair_force() {
  const ContactConstants c = ContactConstants::from(paper_material(45000));
  const double m = sphere_mass(kRadius);
  const T zero = broadcast<T>(0);
  const V3<T> delta{zero, zero, broadcast<T>(4.45e-5)}, none{zero, zero, zero};
  V3<T> shear = none, f = none;
  const double r = 4.45e-5;
  for (int k = 0; k < 2000; ++k)  // LIGGGHTS' set-up evaluation does not advance ξ
    f = ContactLaw<Cohesion, NoRolling>::sphere(c, 1e-6, true, delta, broadcast<T>(r), broadcast<T>(2 * kRadius - r),
                                                broadcast<T>(kRadius), broadcast<T>(kRadius), broadcast<T>(kRadius / 2),
                                                broadcast<T>(std::sqrt(m / 2)), V3<T>{broadcast<T>(0.01), zero, zero},
                                                none, none, none, shear)
            .force;
  if constexpr (std::is_same_v<T, double>) return to_vec3(f);
  else return lane(f, 0);
}

TEST(SjkrCoulombCapVsLiggghts, RepulsiveCapIsTheDefaultAndNetCapIsTangentialReduce) {
  const auto dir = scratch_dir("sjkr_cap");
  const std::string input = std::string(kLiggghtsHeader) +
                            "region reg block -1e-4 1e-4 -1e-4 1e-4 -1e-4 1e-4 units box\n"
                            "create_box 2 reg\nneighbor 5e-6 bin\nneigh_modify delay 0\n" +
                            liggghts_material(45000) +
                            "pair_style gran model hertz tangential history cohesion sjkr ${TR}\n"
                            "pair_coeff * *\n"
                            "create_atoms 1 single 0 0 0 units box\n"
                            "create_atoms 1 single 0 0 4.45e-5 units box\n"
                            "set atom * diameter 4.5e-5 density 7980\n"
                            "velocity all set 0 0 0 units box\nset atom 2 vx 0.01\n"
                            "dump d all custom 2000 dump.${NAME} " +
                            kDumpColumns + "\ndump_modify d sort id format " + kDumpFormat + "\nrun 2000\n";
  run_liggghts(dir, input, {{"TR", ""}, {"NAME", "default"}});
  run_liggghts(dir, input, {{"TR", "tangential_reduce on"}, {"NAME", "reduce"}});
  const DumpAtom lig_default = read_dump(dir / "dump.default")[2000][2];
  const DumpAtom lig_reduce = read_dump(dir / "dump.reduce")[2000][2];
  const Vec3 repulsive = sliding_cohesive_pair_force<SjkrCohesion>();
  const Vec3 net = sliding_cohesive_pair_force<SjkrNetCapCohesion>();
  std::printf("tangential force: repulsive cap %.10e N, LIGGGHTS default %.10e N\n", repulsive.x(), lig_default.f.x());
  std::printf("tangential force: net cap %.10e N, LIGGGHTS tangential_reduce on %.10e N\n", net.x(), lig_reduce.f.x());
  std::printf("normal force: engine %.10e N, LIGGGHTS %.10e N\n", repulsive.z(), lig_default.f.z());
  EXPECT_NEAR(repulsive.x(), lig_default.f.x(), 1e-9 * std::abs(lig_default.f.x()));
  EXPECT_NEAR(repulsive.z(), lig_default.f.z(), 1e-9 * std::abs(lig_default.f.z()));
  EXPECT_NEAR(net.x(), lig_reduce.f.x(), 1e-9 * std::abs(lig_reduce.f.x()));
  EXPECT_NEAR(net.z(), lig_reduce.f.z(), 1e-9 * std::abs(lig_reduce.f.z()));
  // Mixed precision (docs/DESIGN.md "Precision"): the same contact in float lanes, within
  // 1e-6 of LIGGGHTS' double (what float's 6e-8 round-off leaves after 2000 updates of ξ).
  const Vec3 repulsive_float = sliding_cohesive_pair_force<SjkrCohesion, FloatLanes>();
  const Vec3 net_float = sliding_cohesive_pair_force<SjkrNetCapCohesion, FloatLanes>();
  std::printf("mixed precision: tangential %.3e and %.3e, normal %.3e relative to LIGGGHTS\n",
              std::abs(repulsive_float.x() / lig_default.f.x() - 1), std::abs(net_float.x() / lig_reduce.f.x() - 1),
              std::abs(repulsive_float.z() / lig_default.f.z() - 1));
  EXPECT_NEAR(repulsive_float.x(), lig_default.f.x(), 1e-6 * std::abs(lig_default.f.x()));
  EXPECT_NEAR(repulsive_float.z(), lig_default.f.z(), 1e-6 * std::abs(lig_default.f.z()));
  EXPECT_NEAR(net_float.x(), lig_reduce.f.x(), 1e-6 * std::abs(lig_reduce.f.x()));
  EXPECT_NEAR(net_float.z(), lig_reduce.f.z(), 1e-6 * std::abs(lig_reduce.f.z()));
  // The two LIGGGHTS settings differ by the cohesive force, so the comparison discriminates;
  // with the net cap the sliding force is μ times the net normal force F_z on the upper sphere.
  EXPECT_GT(std::abs(lig_default.f.x() - lig_reduce.f.x()), 0.5 * std::abs(lig_reduce.f.x()));
  EXPECT_NEAR(lig_reduce.f.x(), -0.5 * lig_reduce.f.z(), 1e-9 * std::abs(lig_reduce.f.z()));
}

// A sphere bouncing between two frozen spheres 0.5 µm apart while sliding sideways: it
// leaves one contact and touches it again many times within one neighbour-list period.
std::map<long long, DumpAtom> bouncing_in_liggghts(const std::string& skin, const std::string& factor) {
  const auto dir = scratch_dir("bounce");
  const std::string input = std::string(kLiggghtsHeader) +
                            "region reg block -2e-4 2e-4 -2e-4 2e-4 -2e-4 2e-4 units box\n"
                            "create_box 2 reg\nneighbor ${SKIN} bin\nneigh_modify delay 0 ${CDF}\n" +
                            liggghts_material(0) +
                            "create_atoms 2 single 0 0 0 units box\n"
                            "create_atoms 2 single 0 0 9.05e-5 units box\n"
                            "create_atoms 1 single 0 0 4.525e-5 units box\n"
                            "set atom * diameter 4.5e-5 density 7980\n"
                            "group mob type 1\ngroup fro type 2\nvelocity all set 0 0 0 units box\n"
                            "set atom 3 vx 0.02 vz 0.05\nfix fr fro freeze\nfix int mob nve/sphere\n"
                            "dump d mob custom 1000 dump.b " +
                            kDumpColumns + "\ndump_modify d sort id format " + kDumpFormat + "\nrun 1000\n";
  run_liggghts(dir, input, {{"SKIN", skin}, {"CDF", factor}});
  return read_dump(dir / "dump.b")[1000];
}

DumpAtom bouncing_in_engine(double skin) {
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  config.skin = skin;
  const std::vector<ParticleInit> init = {{1, Vec3(0, 0, 0), kRadius, true},
                                          {2, Vec3(0, 0, 9.05e-5), kRadius, true},
                                          {3, Vec3(0, 0, 4.525e-5), kRadius, false, Vec3(0.02, 0, 0.05)}};
  Simulation sim(init, config);
  sim.step(1000);
  const Snapshot s = sim.snapshot();
  for (std::size_t k = 0; k < s.id.size(); ++k)
    if (s.id[k] == 3) return {s.x[k], s.v[k], Vec3::Zero()};
  ADD_FAILURE() << "particle 3 is gone";
  return {};
}

TEST(HistoryVsLiggghts, HistoryIsClearedWhenAContactOpens) {
  const DumpAtom cleared_rebuilt = bouncing_in_liggghts("5e-6", "contact_distance_factor 1.1")[3];
  const DumpAtom cleared_no_rebuild = bouncing_in_liggghts("1e-4", "contact_distance_factor 1.1")[3];
  const DumpAtom stale_no_rebuild = bouncing_in_liggghts("1e-4", "")[3];
  for (double skin : {5e-6, 1e-4}) {
    const DumpAtom engine = bouncing_in_engine(skin);
    const double dx = (engine.x - cleared_rebuilt.x).norm() / kD;
    const double dx_stale = (engine.x - stale_no_rebuild.x).norm() / kD;
    std::printf("skin %g: |x - LIGGGHTS(cleared)| = %.2e d_p, |x - LIGGGHTS(default, stale)| = %.2e d_p\n", skin, dx,
                dx_stale);
    EXPECT_LT(dx, 1e-9);
    EXPECT_LT((engine.v - cleared_rebuilt.v).norm(), 1e-9 * engine.v.norm());
    EXPECT_GT(dx_stale, 1e-4) << "LIGGGHTS' default no longer keeps the stale history";
  }
  // With the history cleared on opening, LIGGGHTS no longer depends on the rebuild times.
  EXPECT_LT((cleared_rebuilt.x - cleared_no_rebuild.x).norm() / kD, 1e-12);
}

// A cohesive collapse: a 40 × 40 frozen floor and, one diameter above it, 1000 mobile spheres
// on a jittered lattice 2 % wider than touching with random velocities up to 5 cm/s; they
// collide, stick (k_c = 35 kJ/m³) and fall onto the floor within the run.
LammpsData collapse_scene() {
  LammpsData data;
  data.density = 7980;
  std::mt19937_64 rng(20240601);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };
  long long id = 1;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) data.particles.push_back({id++, Vec3(i * kD, j * kD, 0), kRadius, true});
  const double a = 1.02 * kD;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) {
        ParticleInit p{id++, Vec3(15 * kD + i * a, 15 * kD + j * a, 2 * kD + k * a), kRadius};
        p.x += 0.01 * kD * Vec3(uniform(), uniform(), uniform());
        p.v = 0.1 * Vec3(uniform(), uniform(), uniform());
        data.particles.push_back(p);
      }
  data.box_lo = Vec3(-100 * kD, -100 * kD, -100 * kD);  // nothing may leave LIGGGHTS' box
  data.box_hi = Vec3(140 * kD, 140 * kD, 140 * kD);
  return data;
}

// The collapse in LIGGGHTS and in the engine with the same Coulomb cap; and, to show that
// the cap matters in this scene, the engine with the other cap against LIGGGHTS at step 2000.
void cohesive_collapse_vs_liggghts(CoulombCap cap) {
  const auto dir = scratch_dir("collapse_" + coulomb_cap_name(cap));
  const LammpsData data = collapse_scene();
  write_lammps_data(dir / "scene.data", data, "cohesive collapse, test SceneVsLiggghts");
  const int long_steps = 20000, dump_every = 500;
  const std::string input = std::string(kLiggghtsHeader) +
                            "read_data scene.data\nneighbor 5e-6 bin\n"
                            "neigh_modify delay 0 contact_distance_factor 1.1 exclude type 2 2\n" +
                            liggghts_material(35000, cap) +
                            "group mobile type 1\ngroup frozen type 2\nfix fr frozen freeze\n"
                            "fix grav all gravity 9.81 vector 0 0 -1\nfix int mobile nve/sphere\n"
                            "compute ke mobile ke\ncompute rke mobile erotate/sphere\n"
                            "thermo_style custom step c_ke c_rke\nthermo_modify norm no format float %.17g\n"
                            "thermo " +
                            std::to_string(dump_every) +
                            "\n"
                            "dump d mobile custom " +
                            std::to_string(dump_every) + " dump.collapse " + kDumpColumns +
                            "\ndump_modify d sort id format " + kDumpFormat + "\nrun " + std::to_string(long_steps) +
                            "\n";
  const std::string screen = run_liggghts(dir, input);
  const auto frames = read_dump(dir / "dump.collapse");
  // The thermo table: step, translational and rotational kinetic energy.
  std::map<long long, double> lig_ke;
  {
    std::istringstream s(screen);
    std::string line;
    bool table = false;
    while (std::getline(s, line)) {
      if (line.find("Step") != std::string::npos && line.find("rke") != std::string::npos) table = true;
      else if (line.rfind("Loop time", 0) == 0) table = false;
      else if (table) {
        std::istringstream w(line);
        long long step;
        double ke, rke;
        if (w >> step >> ke >> rke) lig_ke[step] = ke + rke;
      }
    }
  }
  ASSERT_EQ(lig_ke.size(), static_cast<std::size_t>(long_steps / dump_every + 1));

  // The engine on the same file, and kVariants times more with every velocity scaled by
  // 1 + k·1e-14: those runs part from the first once chaos amplifies round-off, and how far
  // they part is the spread chaos itself allows between any two faithful runs. LIGGGHTS is
  // one more such run: its mean kinetic energy over the run must lie within the ensemble's
  // spread (4 standard deviations of the ensemble's means), and at every output within twice
  // the largest excursion of a perturbed run.
  constexpr int kVariants = 6;
  SimulationConfig config;
  config.material = paper_material(35000);
  config.material.coulomb_cap = cap;
  config.threads = 1;  // ctest runs tests side by side; threads are tested in test_determinism
  const std::vector<ParticleInit> scene = read_lammps_data(dir / "scene.data").particles;
  auto deviation_at_2000 = [&](const Simulation& sim) {
    const Snapshot s = sim.snapshot();
    const auto& frame = frames.at(2000);
    double worst = 0;
    for (std::size_t k = 0; k < s.id.size(); ++k)
      if (!s.frozen[k]) worst = std::max(worst, (s.x[k] - frame.at(s.id[k]).x).norm() / kD);
    return worst;
  };
  std::vector<std::vector<double>> ke(kVariants + 1);
  double short_run_deviation = -1;
  for (int variant = 0; variant <= kVariants; ++variant) {
    std::vector<ParticleInit> init = scene;
    for (ParticleInit& p : init) p.v *= 1 + variant * 1e-14;
    Simulation sim(init, config);
    for (int step = 0; step <= long_steps; step += dump_every) {
      if (step > 0) sim.step(dump_every);
      ke[variant].push_back(sim.kinetic_energy());
      if (variant == 0 && step == 2000) short_run_deviation = deviation_at_2000(sim);
    }
  }
  SimulationConfig other = config;
  other.material.coulomb_cap = cap == CoulombCap::Net ? CoulombCap::Repulsive : CoulombCap::Net;
  Simulation other_cap(scene, other);
  other_cap.step(2000);
  const double other_cap_deviation = deviation_at_2000(other_cap);

  std::printf("step    KE engine (J)   KE LIGGGHTS (J)  LIGGGHTS/engine-1  perturbed engine/engine-1 (first two)\n");
  double peak = 0, worst_lig = 0, worst_chaos = 0, sum_lig = 0;
  std::vector<double> mean(kVariants + 1, 0.0);
  bool agree_before_chaos = true;
  const std::size_t outputs = ke[0].size();
  for (std::size_t k = 0; k < outputs; ++k) {
    const int step = static_cast<int>(k) * dump_every;
    const double e = ke[0][k], l = lig_ke.at(step);
    peak = std::max(peak, e);
    worst_lig = std::max(worst_lig, std::abs(l - e));
    for (int v = 1; v <= kVariants; ++v) worst_chaos = std::max(worst_chaos, std::abs(ke[v][k] - e));
    sum_lig += l / outputs;
    for (int v = 0; v <= kVariants; ++v) mean[v] += ke[v][k] / outputs;
    if (step <= 2000 && std::abs(l / e - 1) > 1e-9) agree_before_chaos = false;
    std::printf("%6d  %.6e    %.6e     %+.2e          %+.2e %+.2e\n", step, e, l, l / e - 1, ke[1][k] / e - 1,
                ke[2][k] / e - 1);
  }
  double ensemble = 0, spread = 0;
  for (double m : mean) ensemble += m / mean.size();
  for (double m : mean) spread += (m - ensemble) * (m - ensemble) / (mean.size() - 1);
  spread = std::sqrt(spread);
  std::printf("max |x - x_LIGGGHTS| after 2000 steps: %.3e d_p (%s cap), %.3e d_p with the other cap\n",
              short_run_deviation, coulomb_cap_name(cap).c_str(), other_cap_deviation);
  std::printf("largest KE difference: LIGGGHTS %.3e J, perturbed engine %.3e J (peak KE %.3e J)\n", worst_lig,
              worst_chaos, peak);
  std::printf("mean KE over the run: engine ensemble %.5e J +- %.2f %% (1 sd of %d runs), LIGGGHTS %.5e J (%+.2f %%)\n",
              ensemble, 100 * spread / ensemble, kVariants + 1, sum_lig, 100 * (sum_lig / ensemble - 1));
  ::testing::Test::RecordProperty("max_deviation_dp_at_2000", std::to_string(short_run_deviation));
  EXPECT_LT(short_run_deviation, 1e-6) << "positions after 2000 steps differ by more than 1e-6 d_p";
  EXPECT_GT(other_cap_deviation, 1e-4) << "the other cap gives the same positions: the scene does not test the cap";
  EXPECT_TRUE(agree_before_chaos) << "kinetic energies differ before chaos sets in";
  // After that, LIGGGHTS may differ from the engine only as much as chaos moves the engine.
  EXPECT_LE(worst_lig, 2 * worst_chaos + 1e-3 * peak);
  EXPECT_LE(std::abs(sum_lig - ensemble), 4 * spread + 1e-3 * ensemble);
}

TEST(SceneVsLiggghts, CohesiveCollapseWithTheRepulsiveCap) { cohesive_collapse_vs_liggghts(CoulombCap::Repulsive); }

TEST(SceneVsLiggghts, CohesiveCollapseWithTheNetCap) { cohesive_collapse_vs_liggghts(CoulombCap::Net); }

}  // namespace
}  // namespace tpms::dem::test
