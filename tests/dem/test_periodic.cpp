// Periodic boundaries (periodic.hpp, docs/DESIGN.md "Periodic boundaries"): a sphere that
// leaves through a periodic face comes back through the opposite one unchanged, a pair across
// the face is the same pair as in the middle of the box, momentum is kept across the faces,
// the neighbour list is the brute-force nearest-image list, and a periodic run gives the same
// bits on 1, 2 and 3 threads and after a restore. No axis periodic: today's kernels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <set>

#include "common/error.hpp"
#include "dem/simulation.hpp"
#include "dem_test_support.hpp"

namespace tpms::dem::test {
namespace {

constexpr double kD = 2 * kRadius;

PeriodicBox box(const std::string& axes, double length) {
  PeriodicBox b;
  for (const char a : axes) b.axis[a - 'x'] = true;
  b.lo = Vec3::Zero();
  b.hi = Vec3::Constant(length);
  return b;
}

// Per id: position, velocity and spin (storage order changes with the re-sorts).
struct ById {
  std::map<std::int64_t, std::size_t> at;
  Snapshot s;
  explicit ById(Snapshot snap) : s(std::move(snap)) {
    for (std::size_t k = 0; k < s.id.size(); ++k) at[s.id[k]] = k;
  }
  Vec3 x(std::int64_t id) const { return s.x[at.at(id)]; }
  Vec3 v(std::int64_t id) const { return s.v[at.at(id)]; }
};

TEST(Periodic, ASphereLeavingThroughAFaceComesBackThroughTheOppositeOneWithItsVelocity) {
  const double length = 12 * kD;
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  config.periodic = box("xy", length);
  const Vec3 v(0.3, -0.2, 0.0);  // leaves through x = L and y = 0
  ParticleInit p{1, Vec3(length - 0.5 * kD, 0.5 * kD, 3 * kD), kRadius};
  p.v = v;
  // A second sphere at rest far away, a third leaving through the open z face: removed.
  ParticleInit down{3, Vec3(3 * kD, 9 * kD, 1.5 * kD), kRadius};
  down.v = Vec3(0.0, 0.0, -0.3);
  const std::vector<ParticleInit> init = {p, {2, Vec3(6 * kD, 6 * kD, 3 * kD), kRadius}, down};
  config.removal_box = RemovalBox{Vec3::Zero(), Vec3(length, length, 6 * kD)};
  Simulation sim(init, config, {});
  const int steps = 2000;  // 0.6 mm along x: out and through the box once more
  sim.step(steps);
  const ById after(sim.snapshot());
  EXPECT_TRUE(after.v(1) == v) << "its velocity changed";
  const Vec3 unwrapped = p.x + steps * config.time_step * v;
  for (int d = 0; d < 2; ++d) {
    // Equal to the unwrapped position less whole periods, to round-off.
    const double periods = (unwrapped[d] - after.x(1)[d]) / length;
    EXPECT_NEAR(periods, std::round(periods), 1e-9) << "axis " << d;
    EXPECT_NE(std::round(periods), 0.0) << "axis " << d << ": it never crossed";
    // In the box (the engine wraps at its rebuilds, a snapshot always).
    EXPECT_GE(after.x(1)[d], 0.0);
    EXPECT_LT(after.x(1)[d], length);
  }
  EXPECT_EQ(after.x(1).z(), unwrapped.z());
  EXPECT_EQ(sim.removed_count(), 1) << "only the sphere through the open face leaves";
  EXPECT_EQ(after.at.count(3), 0u);
}

// Two cohesive spheres pressed together and sliding: once across the x face (and the y face),
// once in the middle of the box. The same pair: the same forces to round-off of the shift.
TEST(Periodic, APairAcrossTheFaceFeelsTheForceOfThePairInTheMiddle) {
  const double length = 10 * kD;
  const auto pair_at = [&](const Vec3& centre) {
    const Vec3 half = 0.47 * kD * Vec3(1, 0.3, 0.2).normalized();
    ParticleInit a{1, centre - half, kRadius}, b{2, centre + half, kRadius * 0.9};
    a.v = Vec3(0.01, 0.02, -0.01);
    b.v = Vec3(-0.01, -0.03, 0.02);
    a.omega = Vec3(200, 0, -100);
    std::vector<ParticleInit> init = {a, b};
    for (auto& p : init) p.x = box("xyz", length).wrapped(p.x);
    return init;
  };
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  config.material = paper_material(35e3);
  config.material.rolling_friction = 0.1;
  config.periodic = box("xyz", length);
  Simulation across(pair_at(Vec3(0, 0, 5 * kD)), config, {});
  Simulation middle(pair_at(Vec3(5 * kD, 5 * kD, 5 * kD)), config, {});
  int touching = 0;
  for (int k = 0; k < 40; ++k) {
    across.step(5);
    middle.step(5);
    const auto ca = across.contacts(), cm = middle.contacts();
    ASSERT_EQ(ca.size(), cm.size()) << "step " << across.step_count();
    if (cm.empty()) continue;
    ++touching;
    const double scale = cm[0].force.norm();
    EXPECT_GT(scale, 0.0);
    EXPECT_LT((ca[0].force - cm[0].force).norm(), 1e-8 * scale) << "step " << across.step_count();
    EXPECT_NEAR(ca[0].overlap, cm[0].overlap, 1e-9 * kD);
  }
  EXPECT_GE(touching, 4);
  const ById a(across.snapshot()), m(middle.snapshot());
  for (const std::int64_t id : {1, 2}) EXPECT_LT((a.v(id) - m.v(id)).norm(), 1e-8 * m.v(id).norm());
}

// 600 spheres in a box periodic along all three axes, no gravity, random velocities, dense
// enough to collide often and to cross the faces many times: the total momentum stays.
TEST(Periodic, MomentumIsKeptAcrossTheFaces) {
  std::mt19937_64 rng(3);
  const double length = 12 * kD;
  std::vector<ParticleInit> init;
  int id = 1;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 6; ++k) {
        ParticleInit p{id++, Vec3((i + 0.5) * 1.2 * kD, (j + 0.5) * 1.2 * kD, (k + 0.5) * 2 * kD),
                       kRadius * (1 + 0.2 * (uniform(rng) - 0.5))};
        p.v = 0.5 * Vec3(uniform(rng) - 0.5, uniform(rng) - 0.5, uniform(rng) - 0.5);
        init.push_back(p);
      }
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  config.material = paper_material(20e3);
  config.periodic = box("xyz", length);
  config.threads = 2;
  Simulation sim(init, config, {});
  const auto momentum = [](const Simulation& s, double& scale) {
    const Snapshot snap = s.snapshot();
    Vec3 p = Vec3::Zero();
    scale = 0.0;
    for (std::size_t k = 0; k < snap.id.size(); ++k) {
      const double m = sphere_mass(snap.radius[k]);
      p += m * snap.v[k];
      scale += m * snap.v[k].norm();
    }
    return p;
  };
  double scale0 = 0.0, scale1 = 0.0;
  const Vec3 p0 = momentum(sim, scale0);
  const ById start(sim.snapshot());
  sim.step(3000);
  const Vec3 p1 = momentum(sim, scale1);
  EXPECT_LT((p1 - p0).norm(), 1e-12 * scale0);
  EXPECT_LT(scale1, 0.9 * scale0) << "few collisions: the test does not test";
  int crossed = 0;  // spheres that left the box by the unwrapped count, i.e. were wrapped
  const ById end(sim.snapshot());
  for (std::int64_t i = 1; i < id; ++i) crossed += (end.x(i) - start.x(i)).cwiseAbs().maxCoeff() > 0.5 * length;
  EXPECT_GT(crossed, 20);
}

// The pair list against brute force over the nearest images, spheres crowded at the faces and
// corners of a box periodic along x and z.
TEST(Periodic, TheNeighbourListIsTheNearestImageListOfBruteForce) {
  std::mt19937_64 rng(7);
  const double length = 8 * kD;
  const PeriodicBox periodic = box("xz", length);
  std::vector<ParticleInit> init;
  for (int id = 1; id <= 400; ++id) {
    Vec3 x;
    for (int d = 0; d < 3; ++d) {
      const double u = uniform(rng);
      x[d] = u < 0.3 ? u / 0.3 * kD : u > 0.7 ? length - (1 - u) / 0.3 * kD : u * length;  // near the faces
    }
    init.push_back({id, x, kRadius * (0.8 + 0.4 * uniform(rng)), id > 350});
  }
  SimulationConfig config;
  config.gravity = Vec3::Zero();
  config.periodic = periodic;
  config.max_overlap_fraction = 10.0;  // overlapping at random: only the list is tested
  Simulation sim(init, config, {});
  const Snapshot s = sim.snapshot();
  const MinimumImage image(periodic);
  std::set<std::pair<std::int64_t, std::int64_t>> expected;
  for (std::size_t i = 0; i < s.id.size(); ++i)
    for (std::size_t j = i + 1; j < s.id.size(); ++j) {
      if (s.frozen[i] && s.frozen[j]) continue;
      const double r = image(Vec3(s.x[i] - s.x[j])).norm();
      if (r < s.radius[i] + s.radius[j]) expected.insert(std::minmax(s.id[i], s.id[j]));
    }
  std::set<std::pair<std::int64_t, std::int64_t>> listed;
  for (const Contact& c : sim.contacts())
    EXPECT_TRUE(listed.insert(std::minmax(c.id_i, c.id_j)).second) << "a pair listed twice";
  EXPECT_GT(expected.size(), 100u);
  EXPECT_EQ(listed, expected);
}

// Spheres raining on a frozen floor in a box periodic along x and y, cohesive and rolling,
// with or without an SDF plane under part of the floor.
struct PeriodicRain {
  std::vector<ParticleInit> init;
  std::vector<std::shared_ptr<const WallField>> walls;
  SimulationConfig config;
};

PeriodicRain periodic_rain(bool walls) {
  std::mt19937_64 rng(5);
  PeriodicRain r;
  const double length = 16 * kD;
  int id = 1;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j)
      if (!walls || i < 8) r.init.push_back({id++, Vec3((i + 0.5) * kD, (j + 0.5) * kD, 0.5 * kD), kRadius, true});
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int k = 0; k < 5; ++k) {
        ParticleInit p{id++, Vec3((i + 0.3) * 1.3 * kD, (j + 0.2) * 1.3 * kD, (1.6 + k * 1.05) * kD),
                       kRadius * (1 + 0.2 * (uniform(rng) - 0.5))};
        p.v = 0.3 * Vec3(uniform(rng) - 0.5, uniform(rng) - 0.5, uniform(rng) - 0.5);
        r.init.push_back(p);
      }
  if (walls) r.walls.push_back(sdf_plane(0.0, 2e-3, 10e-6, 60e-6));
  r.config.material = paper_material(35e3);
  r.config.material.rolling_friction = 0.1;
  r.config.periodic = box("xy", length);
  r.config.removal_box = RemovalBox{Vec3(-1, -1, -kD), Vec3(1, 1, 1)};  // open along x and y
  r.config.reorder_every = 3;
  return r;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_identical(const Simulation& a, const Simulation& b, const std::string& what) {
  const Snapshot sa = a.snapshot(), sb = b.snapshot();
  EXPECT_TRUE(same_bits(sa.id, sb.id)) << what;
  EXPECT_TRUE(same_bits(sa.x, sb.x)) << what;
  EXPECT_TRUE(same_bits(sa.v, sb.v)) << what;
  EXPECT_TRUE(same_bits(sa.omega, sb.omega)) << what;
}

class PeriodicDeterminism : public ::testing::TestWithParam<bool> {};

TEST_P(PeriodicDeterminism, OneTwoAndThreeThreadsAndARestoreGiveTheSameBits) {
  const PeriodicRain r = periodic_rain(GetParam());
  const auto run = [&](int threads) {
    SimulationConfig c = r.config;
    c.threads = threads;
    Simulation sim(r.init, c, r.walls);
    sim.step(600);
    return sim;
  };
  const Simulation one = run(1), two = run(2), three = run(3);
  EXPECT_NE(one.kernel_name().find("periodic"), std::string::npos) << one.kernel_name();
  expect_identical(one, two, "1 vs 2 threads");
  expect_identical(one, three, "1 vs 3 threads");
  EXPECT_EQ(one.removed_count(), 0) << "a sphere left through a periodic face";

  SimulationConfig c = r.config;
  c.threads = 2;
  Simulation first(r.init, c, r.walls);
  first.step(300);
  const auto path = scratch_dir(std::string("periodic_restore") + (GetParam() ? "_sdf" : "")) / "run.ckpt";
  first.save_checkpoint(path);
  Simulation second = Simulation::restore(path, r.walls, 1);
  second.step(300);
  EXPECT_EQ(second.neighbor_rebuilds(), one.neighbor_rebuilds());
  expect_identical(one, second, "restore");
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutAnSdfWall, PeriodicDeterminism, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "SdfWall" : "ParticlesOnly"; });

TEST(Periodic, ABoxTooShortARotatingPartOrABadLengthIsRefusedInOneLine) {
  const std::vector<ParticleInit> one = {{1, Vec3(kD, kD, kD), kRadius}};
  SimulationConfig config;
  config.periodic = box("x", 2.5 * kD);  // under three cells of 2 R + skin
  std::string e = error_of([&] { Simulation(one, config, {}); });
  EXPECT_NE(e.find("periodic axis x"), std::string::npos) << e;
  EXPECT_NE(e.find("three neighbour cells"), std::string::npos) << e;
  config.periodic = box("y", 10 * kD);
  config.periodic.hi.y() = -1.0;
  e = error_of([&] { Simulation(one, config, {}); });
  EXPECT_NE(e.find("periodic axis y"), std::string::npos) << e;
  // A few spheres far apart in a tall column: the grid widens its open axis's cells, never the
  // periodic ones below three.
  config.periodic = box("xy", 10 * kD);
  const std::vector<ParticleInit> far = {{1, Vec3(kD, kD, 0), kRadius}, {2, Vec3(kD, kD, 2000 * kD), kRadius}};
  EXPECT_EQ(error_of([&] { Simulation(far, config, {}).step(10); }), "");
  config.rotation.spin_axis = Vec3(0, 0, 1);
  config.rotation.spin_rate = 10.0;
  e = error_of([&] { Simulation(one, config, {}); });
  EXPECT_NE(e.find("periodic axes 'xy'"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

}  // namespace
}  // namespace tpms::dem::test
