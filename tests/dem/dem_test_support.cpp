#include "dem_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <random>
#include <sstream>
#include <tuple>

#include "common/error.hpp"
#include "dem/plane_wall.hpp"
#include "surface/sdf_grid.hpp"
#include "surface/triangle_mesh.hpp"

namespace tpms::dem::test {

double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

double effective_modulus(const Material& m) {
  return m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
}

ImpactTheory normal_impact_theory(const Material& m, double reff, double meff, double v0) {
  const double es = effective_modulus(m);
  const double ln_e = std::log(m.restitution);
  const double beta = ln_e / std::sqrt(ln_e * ln_e + std::numbers::pi * std::numbers::pi);
  // δ'' as a function of overlap δ and its rate δ' (approach positive).
  auto accel = [&](double d, double dd) {
    if (d <= 0.0) return 0.0;
    const double root = std::sqrt(reff * d);
    const double kn = 4.0 / 3.0 * es * root;
    const double gamma_n = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0 * es * root * meff);
    return -(kn * d + gamma_n * dd) / meff;
  };
  const double h = hertz_contact_time(m, reff, meff, v0) / 20000.0;
  double d = 0.0, dd = v0, t = 0.0;
  for (;;) {
    const double k1d = dd, k1v = accel(d, dd);
    const double k2d = dd + 0.5 * h * k1v, k2v = accel(d + 0.5 * h * k1d, dd + 0.5 * h * k1v);
    const double k3d = dd + 0.5 * h * k2v, k3v = accel(d + 0.5 * h * k2d, dd + 0.5 * h * k2v);
    const double k4d = dd + h * k3v, k4v = accel(d + h * k3d, dd + h * k3v);
    const double d_next = d + h / 6.0 * (k1d + 2 * k2d + 2 * k3d + k4d);
    const double dd_next = dd + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (d_next < 0.0 && t > 0.0) {
      const double f = d / (d - d_next);
      return {-(dd + f * (dd_next - dd)) / v0, t + f * h};
    }
    d = d_next;
    dd = dd_next;
    t += h;
  }
}

double hertz_contact_time(const Material& m, double reff, double meff, double v0) {
  const double es = effective_modulus(m);
  return 2.868 * std::pow(meff * meff / (reff * es * es * v0), 0.2);
}

CohesiveEquilibrium cohesive_equilibrium(const Material& m, double radius) {
  const double es = effective_modulus(m), rs = radius / 2.0, kc = m.cohesion_energy_density;
  auto hertz = [&](double d) { return 4.0 / 3.0 * es * std::sqrt(rs) * std::pow(d, 1.5); };
  auto excess = [&](double d) { return hertz(d) - kc * std::numbers::pi * (2.0 * rs * d - d * d / 4.0); };
  double lo = 1e-6 * radius, hi = 0.5 * radius;  // excess < 0 at lo (cohesion wins), > 0 at hi
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < 0.0 ? lo : hi) = mid;
  }
  const double d = 0.5 * (lo + hi);
  return {d, hertz(d)};
}

FloorScene on_floor(Floor floor, const ParticleInit& sphere) {
  FloorScene s;
  s.init.push_back(sphere);
  if (floor == Floor::SdfPlane) s.walls.push_back(sdf_plane(0.0, 3e-3, 20e-6, 60e-6));
  else s.init.push_back({1000, Vec3(0, 0, -kBigRadius), kBigRadius, true});
  return s;
}

const char* floor_name(Floor f) { return f == Floor::SdfPlane ? "SDF plane" : "frozen sphere"; }

std::shared_ptr<const SdfWall> sdf_plane(double z_top, double half_size, double voxel, double band, double offset) {
  // Grids are slow to build and never change: one per parameter set per test binary.
  static std::map<std::tuple<double, double, double, double>, std::shared_ptr<const surface::SdfGrid>> cache;
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  auto& grid = cache[{z_top, half_size, voxel, band}];
  if (grid) return std::make_shared<const SdfWall>(grid, offset, "test box, top z = " + std::to_string(z_top));
  surface::TriangleMesh box;
  // A slab: its top face is the plane, its other faces lie far from where the tests work.
  const double a = half_size, z0 = z_top - std::max(4.0 * band, 200e-6);
  for (int k = 0; k < 8; ++k) box.vertices.emplace_back(k & 1 ? a : -a, k & 2 ? a : -a, k & 4 ? z_top : z0);
  // Counter-clockwise seen from outside.
  box.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  grid = std::make_shared<const surface::SdfGrid>(surface::SdfGrid::from_mesh(box, voxel, band));
  return std::make_shared<const SdfWall>(grid, offset, "test box, top z = " + std::to_string(z_top));
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::filesystem::path scratch_dir(const std::string& name) {
  static std::mt19937_64 rng(std::random_device{}());
  const auto dir =
      std::filesystem::temp_directory_path() / ("tpms_dem_" + name + "_" + std::to_string(rng() % 1000000000ull));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string run_liggghts(const std::filesystem::path& dir, const std::string& input,
                         const std::vector<std::pair<std::string, std::string>>& vars, int processes) {
  { std::ofstream(dir / "in.test") << input; }
  std::string command = "cd '" + dir.string() + "' && ";
  if (processes > 1) command += "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(processes) + " ";
  command += "liggghts -echo none -log log.liggghts -in in.test";
  for (const auto& [name, value] : vars) command += " -var " + name + " '" + value + "'";
  command += " > screen.txt 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream log(dir / "screen.txt");
  std::stringstream text;
  text << log.rdbuf();
  if (status != 0 || text.str().find("ERROR") != std::string::npos) {
    ADD_FAILURE() << "LIGGGHTS could not run (install the Debian package 'liggghts', "
                     "tools/install_deps.sh); exit status "
                  << status << "; its output ends:\n"
                  << text.str().substr(text.str().size() > 2000 ? text.str().size() - 2000 : 0);
  }
  return text.str();
}

FloorScene rain(bool walls) {
  std::mt19937_64 rng(5);
  auto u = [&] { return uniform(rng) - 0.5; };
  FloorScene s;
  int id = 1;
  const double d = 2 * kRadius;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j) s.init.push_back({id++, Vec3(i * d, j * d, 0.5 * d), kRadius, true});
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 8; ++k) {
        ParticleInit p{id++, Vec3((i + 0.3) * 1.05 * d, (j + 0.2) * 1.05 * d, (1.6 + k * 1.05) * d),
                       kRadius * (1 + 0.2 * u())};
        p.v = 0.2 * Vec3(u(), u(), u());
        s.init.push_back(p);
      }
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      ParticleInit p{id++, Vec3((i + 0.5) * 1.1 * d, (12 + j * 1.1) * d, kRadius - 6e-9), kRadius};
      p.v = Vec3(0.1 * u(), 0.1 * u(), 0);
      s.init.push_back(p);
    }
  if (walls) s.walls.push_back(sdf_plane(0.0, 2e-3, 10e-6, 60e-6));
  return s;
}

RandomContact random_contact(std::mt19937_64& rng, bool sliding) {
  auto u = [&] { return uniform(rng) - 0.5; };
  auto vec = [&](double scale) { return V3<double>{scale * u(), scale * u(), scale * u()}; };
  RandomContact c;
  c.ri = kRadius * (1 + 0.2 * u());
  c.rj = kRadius * (1 + 0.2 * u());
  c.delta = vec(1.0);
  const double dist = (c.ri + c.rj) * (1 - 0.02 * (u() + 0.5));
  c.delta = std::sqrt(dist * dist / squared_norm(c.delta)) * c.delta;
  c.r = std::sqrt(squared_norm(c.delta));
  c.overlap = (c.ri + c.rj) - c.r;
  c.reff = c.ri * c.rj / (c.ri + c.rj);
  c.sqrt_meff = std::sqrt(sphere_mass(c.ri) / 2);
  c.vi = vec(0.1), c.vj = vec(0.1), c.wi = vec(1e3), c.wj = vec(1e3);
  c.shear = vec(sliding ? 1e-6 : 1e-9);
  return c;
}

std::vector<std::shared_ptr<const WallField>> box_of_walls(double side) {
  std::vector<std::shared_ptr<const WallField>> walls;
  for (int d = 0; d < 3; ++d) {
    Vec3 n = Vec3::Zero();
    n[d] = 1;
    walls.push_back(std::make_shared<PlaneWall>(Vec3::Zero(), n));
    walls.push_back(std::make_shared<PlaneWall>(Vec3::Constant(side), -n));
  }
  return walls;
}

}  // namespace tpms::dem::test
