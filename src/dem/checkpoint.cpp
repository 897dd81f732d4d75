// Checkpoints: the complete engine state in one binary file, so a restored run continues bit
// for bit (particles, tangential histories, neighbour lists, forces, counters). The fields are
// listed once (Simulation::checkpoint_fields), for the writer and the reader alike.
#include <algorithm>
#include <cstring>
#include <fstream>
#include <type_traits>

#include "common/error.hpp"
#include "common/output_file.hpp"
#include "dem/force_kernel.hpp"
#include "dem/simulation.hpp"

namespace tpms::dem {

namespace {
constexpr char kMagic[12] = {'T', 'P', 'M', 'S', '-', 'D', 'E', 'M', '-', 'C', 'K', '8'};
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(int) == 4, "counts are stored as 32-bit integers");

// Plain data written as its bytes; Vec3 is three packed doubles (checked above).
template <class T>
constexpr bool kPlain = std::is_trivially_copyable_v<T> || std::is_same_v<T, Vec3>;

class Writer {
 public:
  static constexpr bool reading = false;
  explicit Writer(const std::filesystem::path& path) : out_(path, std::ios::binary) {
    if (!out_) throw Error("cannot open '" + path.string() + "' for writing");
  }
  template <class T>
  void value(const T& v) {
    static_assert(kPlain<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void flag(bool b) { value<std::uint8_t>(b); }
  // A flag written only when set, as the file's last byte: files without it read as before.
  void trailing_flag(bool b) {
    if (b) flag(b);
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
  static constexpr bool reading = true;
  explicit Reader(const std::filesystem::path& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw Error("cannot open the checkpoint '" + path.string() + "'");
  }
  template <class T>
  void value(T& v) {
    static_assert(kPlain<T>);
    in_.read(reinterpret_cast<char*>(&v), sizeof v);
    check();
  }
  template <class T>
  T value() {
    T v;
    value(v);
    return v;
  }
  void flag(bool& b) { b = value<std::uint8_t>() != 0; }
  void trailing_flag(bool& b) {
    b = in_.peek() != std::char_traits<char>::eof();
    if (!b) return in_.clear();
    if (value<std::uint8_t>() != 1 || in_.peek() != std::char_traits<char>::eof()) fail();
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
  const std::filesystem::path& path() const { return path_; }
  [[noreturn]] void fail() { throw Error("'" + path_.string() + "' is not a complete DEM checkpoint of this version"); }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
};
}  // namespace

// Every field in file order. Self is const Simulation when writing, Simulation when reading;
// the walls are not stored, only described (restore() takes them again and checks them).
template <class Io, class Self>
void Simulation::checkpoint_fields(Io& io, Self& sim) {
  auto& cfg = sim.state_.config;
  auto& m = cfg.material;
  for (auto* v : {&m.youngs_modulus, &m.poisson_ratio, &m.density, &m.friction, &m.rolling_friction, &m.restitution,
                  &m.cohesion_energy_density})
    io.value(*v);
  bool net_cap = m.coulomb_cap == CoulombCap::Net;
  io.flag(net_cap);
  io.value(cfg.time_step);
  io.value(cfg.gravity);
  auto& vib = cfg.vibration;
  io.value(vib.direction);
  for (auto* v : {&vib.amplitude, &vib.frequency, &vib.sweep_to, &vib.start, &vib.stop}) io.value(*v);
  auto& rot = cfg.rotation;
  for (auto* v : {&rot.centre, &rot.spin_axis, &rot.tilt_axis}) io.value(*v);
  io.value(rot.spin_rate);
  io.array(rot.tilt);
  io.value(cfg.skin);
  bool has_box = cfg.removal_box.has_value();
  RemovalBox box = cfg.removal_box.value_or(RemovalBox{Vec3::Zero(), Vec3::Zero()});
  io.flag(has_box);
  io.value(box.lo);
  io.value(box.hi);
  for (auto& periodic : cfg.periodic.axis) io.flag(periodic);
  io.value(cfg.periodic.lo);
  io.value(cfg.periodic.hi);
  io.value(cfg.max_overlap_fraction);
  io.value(cfg.reorder_every);
  for (auto* b : {&cfg.switches.cohesion, &cfg.switches.rolling, &cfg.switches.frozen_pairs}) io.flag(*b);
  if constexpr (Io::reading) {
    m.coulomb_cap = net_cap ? CoulombCap::Net : CoulombCap::Repulsive;
    if (has_box) cfg.removal_box = box;
  }
  for (auto* counter : {&sim.step_, &sim.removed_total_, &sim.removed_pending_, &sim.rebuilds_}) io.value(*counter);

  auto& walls = sim.state_.walls;
  std::uint64_t n_walls = walls.size();
  io.value(n_walls);
  if constexpr (Io::reading) {
    if (n_walls != walls.size())
      throw Error("the checkpoint '" + io.path().string() + "' was saved with " + std::to_string(n_walls) +
                  " wall(s), the restart gives " + std::to_string(walls.size()));
    for (std::uint64_t k = 0; k < n_walls; ++k) {
      const std::string saved = io.text();
      if (!walls[k] || walls[k]->description() != saved)
        throw Error("wall " + std::to_string(k) + " differs from the checkpoint's: it was '" + saved + "'");
    }
  } else {
    for (const auto& wall : walls) io.text(wall->description());
  }

  auto& p = sim.state_.particles;
  std::uint64_t n_mobile = p.n_mobile;
  io.value(n_mobile);
  if constexpr (Io::reading) p.n_mobile = n_mobile;
  std::uint64_t side_split = p.side_split;
  io.value(side_split);
  if constexpr (Io::reading) p.side_split = side_split;
  auto& l = sim.state_.pairs;
  auto& c = sim.state_.wall_contacts;
  for (auto* a : {&p.x, &p.v, &p.omega, &p.force, &p.torque}) io.array(*a);
  for (auto* a : {&p.radius, &p.mass, &p.inv_mass, &p.inv_inertia}) io.array(*a);
  io.array(p.id);
  io.array(sim.state_.removed);
  io.array(sim.state_.x_at_build);
  for (auto* a : {&l.first, &l.second}) io.array(*a);
  for (auto* a : {&l.shear, &l.force}) io.array(*a);
  for (auto* a : {&c.particle, &c.wall}) io.array(*a);
  for (auto* a : {&c.shear, &c.force}) io.array(*a);
  io.array(c.overlap);
  io.array(c.normal);
  // Last, and only when mixed: a double run's checkpoint is byte for byte what it was before
  // the precision existed.
  bool mixed = cfg.precision == Precision::Mixed;
  io.trailing_flag(mixed);
  if constexpr (Io::reading) cfg.precision = mixed ? Precision::Mixed : Precision::Double;
}

void Simulation::save_checkpoint(const std::filesystem::path& path) const {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    Writer w(tmp);
    for (char c : kMagic) w.value(c);
    checkpoint_fields(w, *this);
    w.finish(tmp);
  });
}

Simulation Simulation::restore(const std::filesystem::path& path, std::vector<std::shared_ptr<const WallField>> walls,
                               int threads) {
  Reader r(path);
  for (char c : kMagic)
    if (r.value<char>() != c) r.fail();
  Simulation sim;
  sim.state_.walls = std::move(walls);
  checkpoint_fields(r, sim);
  sim.state_.config.threads = threads;
  const Particles& p = sim.state_.particles;
  const PairList& l = sim.state_.pairs;
  const WallContactList& c = sim.state_.wall_contacts;
  const std::size_t n = p.x.size();
  const std::size_t n_walls = sim.state_.walls.size();
  if (p.n_mobile > n || p.side_split >= std::max<std::size_t>(p.n_mobile, 1) || p.v.size() != n || p.id.size() != n ||
      sim.state_.removed.size() != p.n_mobile || sim.state_.x_at_build.size() != p.n_mobile ||
      l.second.size() != l.first.size() || l.shear.size() != l.first.size() || l.force.size() != l.first.size() ||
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
  validate(sim.state_.config.material);
  sim.state_.pairs.index(p, sim.state_.config.periodic, threads);
  sim.state_.wall_contacts.index(static_cast<int>(p.n_mobile));
  sim.start(false);
  return sim;
}

}  // namespace tpms::dem
