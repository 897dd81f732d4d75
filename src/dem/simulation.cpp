#include "dem/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <numeric>

#include "common/error.hpp"
#include "dem/drift.hpp"
#include "dem/force_kernel.hpp"
#include "dem/runaway_guard.hpp"
#include "dem/spatial_order.hpp"
#include "dem/time_step_guard.hpp"

namespace tpms::dem {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
std::string id_text(std::int64_t id) { return "id " + std::to_string(id); }
}  // namespace

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

Simulation::Simulation(const std::vector<ParticleInit>& particles, const SimulationConfig& config,
                       std::vector<std::shared_ptr<const WallField>> walls) {
  state_.config = config;
  validate(state_.config.material);
  if (!(state_.config.skin > 0.0)) throw Error("the neighbour skin must be > 0 m");
  if (!(state_.config.max_overlap_fraction > 0.0)) throw Error("the overlap guard fraction must be > 0");
  if (!state_.config.gravity.allFinite()) throw Error("gravity must be finite");
  if (particles.empty()) throw Error("a simulation needs at least one particle");
  for (const auto& w : walls)
    if (!w) throw Error("a wall of the simulation is missing (null)");
  if (state_.config.periodic.any()) {
    validate(state_.config.periodic);
    if (state_.config.rotation.active())
      throw Error("periodic axes '" + state_.config.periodic.axes() +
                  "' and a rotating or tilting part cannot be combined: the images of a periodic scene do not turn with it");
    if (state_.config.switches.frozen_pairs)
      throw Error("periodic axes '" + state_.config.periodic.axes() +
                  "' and list_frozen_pairs (the cost study's frozen pairs) cannot be combined");
  }
  state_.particles = Particles(particles, state_.config.material.density);
  state_.walls = std::move(walls);
  start(true);
}

void Simulation::start(bool fresh) {
  EngineState& s = state_;
  const Particles& p = s.particles;
  s.law = ContactConstants::from(s.config.material);
  s.threads = state_.config.threads > 0 ? state_.config.threads : omp_get_max_threads();

  double r_min = p.radius.empty() ? 0.0 : *std::min_element(p.radius.begin(), p.radius.end());
  double r_max = p.radius.empty() ? 0.0 : *std::max_element(p.radius.begin(), p.radius.end());
  std::string warning;
  warnings_.clear();
  const auto keep_warning = [&] {
    if (warning.empty()) return;
    warnings_.push_back(warning);
    std::cerr << warning << "\n";
  };
  check_time_step(s.config.time_step, state_.config.material, r_min, warning);
  keep_warning();
  if (s.config.vibration.active()) {
    validate(s.config.vibration);
    check_vibration(s.config.time_step, s.config.material, r_min, s.config.vibration, warning);
    keep_warning();
  }
  if (s.config.rotation.active()) {
    validate(s.config.rotation);
    check_rotation(s.config.time_step, s.config.material, r_min, s.config.rotation, rotation_reach(s), warning);
    keep_warning();
  }
  for (const auto& w : s.walls)
    if (!(w->reach() > r_max + s.config.skin))
      throw Error("wall '" + w->description() + "' resolves distances only up to " + std::to_string(w->reach() * 1e6) +
                  " um, less than the largest radius plus skin (" + std::to_string((r_max + s.config.skin) * 1e6) +
                  " um): build its grid with a wider band");

  s.samplers.clear();
  s.samplers.resize(s.threads);
  for (auto& per_thread : s.samplers)
    for (const auto& w : s.walls) per_thread.push_back(w->sampler());

  s.image = MinimumImage(s.config.periodic);
  s.removal = s.config.removal_box;
  if (s.removal)
    for (int d = 0; d < 3; ++d)
      if (s.config.periodic.axis[d]) s.removal->lo[d] = -kInfinity, s.removal->hi[d] = kInfinity;
  const KernelSwitches& on = state_.config.switches;
  kernel_ = make_force_kernel(on.cohesion || s.law.cohesion > 0.0, state_.config.material.coulomb_cap,
                              on.rolling || s.law.rolling_friction > 0.0, !s.walls.empty(), s.config.periodic.any(),
                              s.config.precision);
  if (fresh) {
    s.removed.assign(p.mobile_count(), 0);
    rebuild();
    compute_forces(false, true, Kick::None);  // the set-up evaluation: histories are not advanced (LIGGGHTS setup)
  }
  runaway_speed_ = runaway_speed(s);
}

std::string Simulation::kernel_name() const { return kernel_->name(); }

void Simulation::set_gravity(const Vec3& g) {
  if (!g.allFinite()) throw Error("gravity must be finite");
  state_.config.gravity = g;
  runaway_speed_ = runaway_speed(state_);
}

void Simulation::quench() {
  std::fill(state_.particles.v.begin(), state_.particles.v.end(), Vec3::Zero());
  std::fill(state_.particles.omega.begin(), state_.particles.omega.end(), Vec3::Zero());
}

void Simulation::turn_frame(std::int64_t from_step) {
  FrameStep& f = state_.frame;
  const Rotation& r = state_.config.rotation;
  const double dt = state_.config.time_step;
  const double t0 = static_cast<double>(from_step) * dt, t1 = static_cast<double>(from_step + 1) * dt;
  // A held tilt turns nothing: the plain drift, without the round-off of a change of frame.
  f.turning = r.spin_rate != 0.0 || r.angle(t0) != r.angle(t1) || r.angle_rate(t0) != 0.0 || r.angle_rate(t1) != 0.0;
  if (!f.turning) return;
  f.centre = r.centre;
  f.omega_from = r.angular_velocity(t0);
  f.omega_to = r.angular_velocity(t1);
  f.turn = frame_turn(r, t0, t1);
}

void Simulation::rebuild() {
  EngineState& s = state_;
  Particles& p = s.particles;
  const bool carry = rebuilds_ > 0;
  std::vector<int> map;
  if (carry) {
    map.resize(p.size());
    std::iota(map.begin(), map.end(), 0);
  }
  if (removed_pending_ > 0) {
    std::vector<std::uint8_t> keep(p.size(), 1);
    for (std::size_t i = 0; i < p.mobile_count(); ++i) keep[i] = !s.removed[i];
    const std::vector<int> compacted = p.compact(keep);
    for (int& m : map) m = compacted[m];
    s.removed.assign(p.mobile_count(), 0);
    removed_pending_ = 0;
  }
  // Into the periodic box: between rebuilds a pair's image stays the same (periodic.hpp).
  if (s.config.periodic.any())
    for (Vec3& x : p.x) x = s.config.periodic.wrapped(x);
  // Every particle may have left (an SDF-walled cell that drained): nothing to bin then.
  const double r_max = p.size() > 0 ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
  const double cell = 2.0 * r_max + s.config.skin;
  if (state_.config.reorder_every > 0 && rebuilds_ % state_.config.reorder_every == 0) {
    grid_.build(p.x, p.size(), cell, s.config.periodic);
    const SpatialOrder sorted = spatial_order(p, grid_, gravity_at(step_));
    const std::vector<int>& order = sorted.order;
    std::vector<int> position(p.size());
    for (std::size_t k = 0; k < order.size(); ++k) position[order[k]] = static_cast<int>(k);
    p.permute(order);
    p.side_split = sorted.side_split;
    for (int& m : map)
      if (m >= 0) m = position[m];
  }
  grid_.build(p.x, p.size(), cell, s.config.periodic);
  s.pairs.build(p, grid_, s.config.skin, s.config.periodic, map, s.threads);
  if (state_.config.switches.frozen_pairs) s.frozen_pairs.build(p, grid_, s.config.skin);
  s.wall_contacts.build(p, s.samplers, s.config.skin, map, s.threads, step_ + 1);
  s.x_at_build.assign(p.x.begin(), p.x.begin() + p.mobile_count());
  ++rebuilds_;
}

Vec3 Simulation::gravity_at(std::int64_t at) const {
  const SimulationConfig& c = state_.config;
  const double t = static_cast<double>(at) * c.time_step;
  return c.rotation.active() ? Vec3(c.rotation.orientation(t).transpose() * c.gravity) : c.gravity;
}

DriftWatch Simulation::compute_forces(bool update_history, bool record, Kick kick) {
  // The forces are those at the end of the step under way (at the set-up evaluation, now).
  const std::int64_t at = step_ + (update_history ? 1 : 0);
  const double t = static_cast<double>(at) * state_.config.time_step;
  const SimulationConfig& c = state_.config;
  const Vec3 gravity = gravity_at(at);
  state_.body_acceleration = c.vibration.active() ? Vec3(gravity - c.vibration.acceleration(t)) : gravity;
  // The kernel drifts each particle into the next step (Kick::CloseOpenDrift) as it completes it.
  if (kick == Kick::CloseOpenDrift) turn_frame(at);
  const ForceOutcome outcome = kernel_->compute(state_, update_history, record, kick);
  const OverlapBreach& breach = outcome.breach;
  if (breach.pair < 0 && breach.wall_contact < 0) return outcome.drift;
  const Particles& p = state_.particles;
  char text[200];
  std::string who;
  double ratio;
  if (breach.pair >= 0) {
    const int i = state_.pairs.first[breach.pair], j = state_.pairs.second[breach.pair];
    const double overlap = p.radius[i] + p.radius[j] - state_.image(Vec3(p.x[i] - p.x[j])).norm();
    ratio = overlap / std::min(p.radius[i], p.radius[j]);
    who = "particles " + id_text(p.id[i]) + " and " + id_text(p.id[j]) + " overlap";
  } else {
    const int k = static_cast<int>(breach.wall_contact);
    const int i = state_.wall_contacts.particle[k];
    ratio = state_.wall_contacts.overlap[k] / p.radius[i];
    who = "particle " + id_text(p.id[i]) + " overlaps wall " + std::to_string(state_.wall_contacts.wall[k]);
  }
  std::snprintf(text, sizeof text,
                " by %.3g of the smaller radius, beyond the limit %.3g (max_overlap_fraction): the "
                "time step is too large for the impact speeds, or the packing starts too dense",
                ratio, state_.config.max_overlap_fraction);
  throw Error("step " + std::to_string(step_ + (update_history ? 1 : 0)) + ": " + who + text);
}

void Simulation::step(std::int64_t n) {
  EngineState& s = state_;
  Particles& p = s.particles;
  const double dtf = 0.5 * s.config.time_step;
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  DriftWatch watch;  // of this step's drift
  for (std::int64_t k = 0; k < n; ++k) {
    const Clock::time_point t0 = Clock::now();
    if (k == 0) {
      // A call's first step: the state is at a full step, so the opening half kick and the
      // drift take a pass of their own; the kernel does both for the steps after it.
      const int n_mobile = static_cast<int>(p.mobile_count());
      turn_frame(step_);
      DriftWatch opened;
#pragma omp parallel for num_threads(s.threads) if (n_mobile >= kParallelMin) schedule(dynamic, kMaxPairBlock) \
    reduction(merge_drift                                                                                      \
              : opened)
      for (int i = 0; i < n_mobile; ++i) {
        p.v[i] += dtf * p.inv_mass[i] * p.force[i];
        p.omega[i] += dtf * p.inv_inertia[i] * p.torque[i];
        drift(s, i, opened);
      }
      watch = opened;
    }
    if (!(watch.probe == 0.0))  // some sum is not finite (or overflowed): find the first particle
      for (std::size_t i = 0; i < p.mobile_count(); ++i)
        if (!p.x[i].allFinite() || !p.v[i].allFinite() || !p.omega[i].allFinite())
          throw Error("step " + std::to_string(step_ + 1) + ": particle " + id_text(p.id[i]) +
                      " has a non-finite position or velocity (the run diverged)");
    if (watch.max_v2 > runaway_speed_ * runaway_speed_) runaway(watch.max_v2);
    removed_total_ += watch.newly_removed;
    removed_pending_ += watch.newly_removed;
    const Clock::time_point t1 = Clock::now();
    if (watch.lists_expired(s.config.skin)) rebuild();
    const Clock::time_point t2 = Clock::now();
    // The closing half kick, and, but after the call's last step, the next step's opening
    // kick and drift, are done by the kernel as it completes each force; contacts()
    // reports a call's last step.
    const bool last = k == n - 1;
    watch = compute_forces(true, last, last ? Kick::Close : Kick::CloseOpenDrift);
    const Clock::time_point t3 = Clock::now();
    times_.integration += seconds(t0, t1);
    times_.rebuilds += seconds(t1, t2);
    times_.forces += seconds(t2, t3);
    ++step_;
  }
}

void Simulation::runaway(double max_v2) const {
  const Particles& p = state_.particles;
  std::size_t i = 0;
  while (i + 1 < p.mobile_count() && p.v[i].squaredNorm() != max_v2) ++i;
  char text[400];
  std::snprintf(text, sizeof text,
                ": particle %s moves at %.3g m/s, more than the %.3g m/s the scene's energy allows "
                "(start speeds, gravity over the removal box, stored elastic and cohesive energy; "
                "runaway_guard.hpp): energy is growing, the run is unstable",
                id_text(p.id[i]).c_str(), std::sqrt(max_v2), runaway_speed_);
  throw Error("step " + std::to_string(step_ + 1) + text);
}

void Simulation::run(std::int64_t n, std::int64_t every, const std::function<void(const Simulation&)>& observe) {
  if (every <= 0) throw Error("the observation interval must be at least one step");
  for (std::int64_t done = 0; done < n;) {
    const std::int64_t chunk = std::min(every, n - done);
    step(chunk);
    done += chunk;
    observe(*this);
  }
}

std::int64_t Simulation::present_mobile_count() const {
  return static_cast<std::int64_t>(state_.particles.mobile_count()) - removed_pending_;
}

Snapshot Simulation::snapshot() const {
  const Particles& p = state_.particles;
  Snapshot out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (is_removed(i)) continue;
    out.id.push_back(p.id[i]);
    out.x.push_back(state_.config.periodic.any() ? state_.config.periodic.wrapped(p.x[i]) : p.x[i]);
    out.v.push_back(p.v[i]);
    out.omega.push_back(p.omega[i]);
    out.radius.push_back(p.radius[i]);
    out.frozen.push_back(p.is_frozen(i));
  }
  return out;
}

double Simulation::kinetic_energy() const {
  const Particles& p = state_.particles;
  double e = 0.0;
  for (std::size_t i = 0; i < p.mobile_count(); ++i) {
    if (is_removed(i)) continue;
    const double inertia = 0.4 * p.mass[i] * p.radius[i] * p.radius[i];
    e += 0.5 * p.mass[i] * p.v[i].squaredNorm() + 0.5 * inertia * p.omega[i].squaredNorm();
  }
  return e;
}

std::optional<Vec3> Simulation::pair_history(std::int64_t id_a, std::int64_t id_b) const {
  const Particles& p = state_.particles;
  const PairList& L = state_.pairs;
  for (std::size_t k = 0; k < L.size(); ++k) {
    const std::int64_t a = p.id[L.first[k]], b = p.id[L.second[k]];
    if (a == id_a && b == id_b) return L.shear[k];
    if (a == id_b && b == id_a) return Vec3(-L.shear[k]);
  }
  return std::nullopt;
}

std::vector<Contact> Simulation::contacts() const {
  const Particles& p = state_.particles;
  const PairList& L = state_.pairs;
  std::vector<Contact> out;
  for (std::size_t k = 0; k < L.size(); ++k) {
    const int i = L.first[k], j = L.second[k];
    if (is_removed(i) || is_removed(j)) continue;
    const Vec3 delta = state_.image(Vec3(p.x[i] - p.x[j]));
    const double r = delta.norm();
    const double overlap = p.radius[i] + p.radius[j] - r;
    if (!(overlap > 0.0)) continue;
    const Vec3 n = delta / r;
    const Vec3 f = L.force[k];
    out.push_back({p.id[i], p.id[j], p.is_frozen(j), overlap, n, f, f.dot(n)});
  }
  const WallContactList& W = state_.wall_contacts;
  for (std::size_t k = 0; k < W.size(); ++k) {
    const int i = W.particle[k];
    if (is_removed(i) || !(W.overlap[k] > 0.0)) continue;
    out.push_back({p.id[i], -1 - W.wall[k], false, W.overlap[k], W.normal[k], W.force[k], W.force[k].dot(W.normal[k])});
  }
  return out;
}

}  // namespace tpms::dem
