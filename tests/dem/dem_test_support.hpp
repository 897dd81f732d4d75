#pragma once
// Shared by the DEM tests: the PHYSICS.md §2 theory the tests compare against (written out again
// here, independently of src/dem), an SDF plane, running LIGGGHTS, and random numbers.
#include <filesystem>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "common/vec3.hpp"
#include "dem/lane_vec3.hpp"
#include "dem/material.hpp"
#include "dem/particles.hpp"
#include "dem/sdf_wall.hpp"

namespace tpms::dem::test {

inline constexpr double kRadius = 22.5e-6;  // d_p / 2, PHYSICS.md §1

// Uniform in [0, 1), from the top 53 bits: the same numbers on every platform.
inline double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double sphere_mass(double radius, double density = 7980.0);
double effective_modulus(const Material& m);  // E*

// The PHYSICS.md §2 normal law m* δ'' = −(k_n δ + γ_n δ') for an impact at speed v0, solved with
// RK4 at 1/20000 of the contact time: restitution and contact duration.
struct ImpactTheory {
  double restitution;
  double duration;  // s
};
ImpactTheory normal_impact_theory(const Material& m, double reff, double meff, double v0);
// Hertz (1882): the undamped contact time 2.868 (m*² / (R* E*² v0))^(1/5).
double hertz_contact_time(const Material& m, double reff, double meff, double v0);

// The equilibrium of two equal spheres where Hertz balances SJKR (PHYSICS.md §2 check): the root of
// 4/3 E* √R* δ^{3/2} = k_c π (2R*δ − δ²/4) (bisection), and the force there.
struct CohesiveEquilibrium {
  double overlap;  // m
  double force;    // N
};
CohesiveEquilibrium cohesive_equilibrium(const Material& m, double radius);

// An SDF wall whose surface is the plane z = z_top over |x|, |y| < half_size: the grid of a
// closed slab mesh (solid below z_top). Trilinear interpolation of a planar distance is exact,
// so any voxel gives the plane away from the slab's edges.
std::shared_ptr<const SdfWall> sdf_plane(double z_top, double half_size, double voxel, double band,
                                         double offset = 0.0);

// A horizontal floor under a sphere: an SDF plane at z = 0, or a frozen sphere of radius
// 10 m whose top is at z = 0 (flat to 1e-4 over the millimetres the sphere travels).
enum class Floor { SdfPlane, FrozenSphere };
inline constexpr double kBigRadius = 10.0;
struct FloorScene {
  std::vector<ParticleInit> init;
  std::vector<std::shared_ptr<const WallField>> walls;
};
FloorScene on_floor(Floor floor, const ParticleInit& sphere);
const char* floor_name(Floor f);

// A frozen floor of 20 × 10 spheres, 800 mobile spheres (radii R(1 ± 10 %), velocities up to
// 10 cm/s) raining onto it, and 100 more beside it at the static overlap of an SDF plane
// (given with `walls`, under part of the floor), sliding in random directions: contacts of
// every kind, cohesive and rolling if the material asks.
FloorScene rain(bool walls);

// A random touching sphere pair for the lane tests, its geometry formed as the kernels form it:
// radii R(1 ± 10 %), overlap up to 2 % of R_i + R_j, velocities up to 5 cm/s, spins up to
// 500 rad/s, and a spring of about 1 µm (sliding) or 1 nm (sticking).
struct RandomContact {
  V3<double> delta, vi, vj, wi, wj, shear;
  double r, overlap, ri, rj, reff, sqrt_meff;
};
RandomContact random_contact(std::mt19937_64& rng, bool sliding);

// The six plane walls of the box [0, side]³, normals inward.
std::vector<std::shared_ptr<const WallField>> box_of_walls(double side);

// The message of the tpms::Error that f throws; empty if it throws none.
std::string error_of(const std::function<void()>& f);

// A fresh empty directory under the system temp directory.
std::filesystem::path scratch_dir(const std::string& name);

// Runs LIGGGHTS on `input` in `dir` (argument -var pairs appended); returns its log text.
// Fails the calling test (ADD_FAILURE) with the reason if LIGGGHTS cannot be run or errs.
std::string run_liggghts(const std::filesystem::path& dir, const std::string& input,
                         const std::vector<std::pair<std::string, std::string>>& vars = {}, int processes = 1);

}  // namespace tpms::dem::test
