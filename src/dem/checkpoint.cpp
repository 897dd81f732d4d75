// Checkpoints: the complete engine state in one binary file, so a restored run continues bit
// for bit (particles, tangential histories, neighbour lists, forces, counters).
#include <cstring>
#include <fstream>
#include <type_traits>

#include "common/error.hpp"
#include "common/output_file.hpp"
#include "dem/force_kernel.hpp"
#include "dem/simulation.hpp"

namespace tpms::dem {

namespace {
constexpr char kMagic[12] = {'T', 'P', 'M', 'S', '-', 'D', 'E', 'M', '-', 'C', 'K', '4'};
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

// Plain data written as its bytes; Vec3 is three packed doubles (checked above).
template <class T>
constexpr bool kPlain = std::is_trivially_copyable_v<T> || std::is_same_v<T, Vec3>;

class Writer {
 public:
  explicit Writer(const std::filesystem::path& path) : out_(path, std::ios::binary) {
    if (!out_) throw Error("cannot open '" + path.string() + "' for writing");
  }
  template <class T>
  void value(const T& v) {
    static_assert(kPlain<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void array(const std::vector<T>& a) {
    static_assert(kPlain<T>);
    value<std::uint64_t>(a.size());
    out_.write(reinterpret_cast<const char*>(a.data()), static_cast<std::streamsize>(a.size() * sizeof(T)));
  }
  void text(const std::string& s) {
    value<std::uint64_t>(s.size());
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  void finish(const std::filesystem::path& path) {
    out_.close();
    if (!out_) throw Error("writing the checkpoint '" + path.string() + "' failed (disk full?)");
  }

 private:
  std::ofstream out_;
};

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw Error("cannot open the checkpoint '" + path.string() + "'");
  }
  template <class T>
  T value() {
    T v;
    in_.read(reinterpret_cast<char*>(&v), sizeof v);
    check();
    return v;
  }
  template <class T>
  void array(std::vector<T>& a) {
    const auto n = value<std::uint64_t>();
    if (n > (1ull << 34)) fail();
    a.resize(n);
    in_.read(reinterpret_cast<char*>(a.data()), static_cast<std::streamsize>(n * sizeof(T)));
    check();
  }
  std::string text() {
    const auto n = value<std::uint64_t>();
    if (n > (1u << 20)) fail();
    std::string s(n, '\0');
    in_.read(s.data(), static_cast<std::streamsize>(n));
    check();
    return s;
  }
  void check() {
    if (!in_) fail();
  }
  [[noreturn]] void fail() {
    throw Error("'" + path_.string() + "' is not a complete DEM checkpoint of this version");
  }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
};

template <class Stream>
void material_fields(Stream&& s, Material& m) {
  s(m.youngs_modulus);
  s(m.poisson_ratio);
  s(m.density);
  s(m.friction);
  s(m.rolling_friction);
  s(m.restitution);
  s(m.cohesion_energy_density);
}
}  // namespace

void Simulation::save_checkpoint(const std::filesystem::path& path) const {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    Writer w(tmp);
    for (char c : kMagic) w.value(c);
    Material m = config_.material;
    material_fields([&](double& v) { w.value(v); }, m);
    w.value<std::uint8_t>(m.coulomb_cap == CoulombCap::Net);
    w.value(config_.time_step);
    w.value(config_.gravity);
    w.value(config_.skin);
    w.value<std::uint8_t>(config_.removal_box.has_value());
    const RemovalBox box = config_.removal_box.value_or(RemovalBox{Vec3::Zero(), Vec3::Zero()});
    w.value(box.lo);
    w.value(box.hi);
    w.value(config_.max_overlap_fraction);
    w.value<std::int32_t>(config_.reorder_every);
    w.value<std::uint8_t>(config_.switches.cohesion);
    w.value<std::uint8_t>(config_.switches.rolling);
    w.value<std::uint8_t>(config_.switches.frozen_pairs);
    w.value(step_);
    w.value(removed_total_);
    w.value(removed_pending_);
    w.value(rebuilds_);
    w.value<std::uint64_t>(state_.walls.size());
    for (const auto& wall : state_.walls) w.text(wall->description());
    const Particles& p = state_.particles;
    w.value<std::uint64_t>(p.n_mobile);
    w.array(p.x);
    w.array(p.v);
    w.array(p.omega);
    w.array(p.force);
    w.array(p.torque);
    w.array(p.radius);
    w.array(p.mass);
    w.array(p.inv_mass);
    w.array(p.inv_inertia);
    w.array(p.id);
    w.array(state_.removed);
    w.array(state_.x_at_build);
    const PairList& l = state_.pairs;
    w.array(l.first);
    w.array(l.second);
    w.array(l.shear);
    w.array(l.force);
    const WallContactList& c = state_.wall_contacts;
    w.array(c.particle);
    w.array(c.wall);
    w.array(c.shear);
    w.array(c.force);
    w.array(c.overlap);
    w.array(c.normal);
    w.finish(tmp);
  });
}

Simulation Simulation::restore(const std::filesystem::path& path,
                               std::vector<std::shared_ptr<const WallField>> walls, int threads) {
  Reader r(path);
  for (char c : kMagic)
    if (r.value<char>() != c) r.fail();
  Simulation sim;
  SimulationConfig& cfg = sim.config_;
  material_fields([&](double& v) { v = r.value<double>(); }, cfg.material);
  cfg.material.coulomb_cap = r.value<std::uint8_t>() != 0 ? CoulombCap::Net : CoulombCap::Repulsive;
  cfg.time_step = r.value<double>();
  cfg.gravity = r.value<Vec3>();
  cfg.skin = r.value<double>();
  const bool has_box = r.value<std::uint8_t>() != 0;
  RemovalBox box{r.value<Vec3>(), r.value<Vec3>()};
  if (has_box) cfg.removal_box = box;
  cfg.max_overlap_fraction = r.value<double>();
  cfg.reorder_every = r.value<std::int32_t>();
  cfg.switches.cohesion = r.value<std::uint8_t>() != 0;
  cfg.switches.rolling = r.value<std::uint8_t>() != 0;
  cfg.switches.frozen_pairs = r.value<std::uint8_t>() != 0;
  cfg.threads = threads;
  sim.step_ = r.value<std::int64_t>();
  sim.removed_total_ = r.value<std::int64_t>();
  sim.removed_pending_ = r.value<std::int64_t>();
  sim.rebuilds_ = r.value<std::int64_t>();
  const auto n_walls = r.value<std::uint64_t>();
  if (n_walls != walls.size())
    throw Error("the checkpoint '" + path.string() + "' was saved with " + std::to_string(n_walls) +
                " wall(s), the restart gives " + std::to_string(walls.size()));
  for (std::size_t k = 0; k < n_walls; ++k) {
    const std::string saved = r.text();
    if (!walls[k] || walls[k]->description() != saved)
      throw Error("wall " + std::to_string(k) + " differs from the checkpoint's: it was '" + saved + "'");
  }
  Particles& p = sim.state_.particles;
  p.n_mobile = r.value<std::uint64_t>();
  r.array(p.x);
  r.array(p.v);
  r.array(p.omega);
  r.array(p.force);
  r.array(p.torque);
  r.array(p.radius);
  r.array(p.mass);
  r.array(p.inv_mass);
  r.array(p.inv_inertia);
  r.array(p.id);
  r.array(sim.state_.removed);
  r.array(sim.state_.x_at_build);
  PairList& l = sim.state_.pairs;
  r.array(l.first);
  r.array(l.second);
  r.array(l.shear);
  r.array(l.force);
  WallContactList& c = sim.state_.wall_contacts;
  r.array(c.particle);
  r.array(c.wall);
  r.array(c.shear);
  r.array(c.force);
  r.array(c.overlap);
  r.array(c.normal);
  const std::size_t n = p.x.size();
  if (p.n_mobile > n || p.v.size() != n || p.id.size() != n || sim.state_.removed.size() != p.n_mobile ||
      sim.state_.x_at_build.size() != p.n_mobile || l.second.size() != l.first.size() ||
      l.shear.size() != l.first.size() || l.force.size() != l.first.size() ||
      c.wall.size() != c.particle.size())
    r.fail();
  for (std::size_t k = 0; k < l.first.size(); ++k)
    if (l.first[k] < 0 || l.first[k] >= static_cast<int>(p.n_mobile) || l.second[k] <= l.first[k] ||
        l.second[k] >= static_cast<int>(n))
      r.fail();
  for (std::size_t k = 0; k < c.particle.size(); ++k)
    if (c.particle[k] < 0 || c.particle[k] >= static_cast<int>(p.n_mobile) || c.wall[k] < 0 ||
        c.wall[k] >= static_cast<int>(n_walls))
      r.fail();
  validate(cfg.material);
  l.index(p, threads);
  c.index(static_cast<int>(p.n_mobile));
  sim.state_.walls = std::move(walls);
  sim.start(false);
  return sim;
}

}  // namespace tpms::dem
