#include "dem/particles.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <unordered_set>

#include "common/error.hpp"

namespace tpms::dem {

namespace {
template <class T>
void apply_order(std::vector<T>& a, const std::vector<int>& order) {
  std::vector<T> b(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
  a.swap(b);
}
}  // namespace

Particles::Particles(const std::vector<ParticleInit>& init, double density) {
  std::unordered_set<std::int64_t> seen;
  seen.reserve(init.size());
  for (const ParticleInit& p : init) {
    if (!seen.insert(p.id).second) throw Error("particle id " + std::to_string(p.id) + " is repeated");
    if (!(p.radius > 0.0) || !std::isfinite(p.radius))
      throw Error("particle id " + std::to_string(p.id) + " has radius " + std::to_string(p.radius) +
                  " m; it must be > 0");
    if (!p.x.allFinite() || !p.v.allFinite() || !p.omega.allFinite())
      throw Error("particle id " + std::to_string(p.id) + " has a non-finite position or velocity");
  }
  const std::size_t n = init.size();
  x.reserve(n);
  for (int pass = 0; pass < 2; ++pass) {
    for (const ParticleInit& p : init) {
      if (p.frozen != (pass == 1)) continue;
      const double m = density * 4.0 / 3.0 * std::numbers::pi * p.radius * p.radius * p.radius;
      x.push_back(p.x);
      v.push_back(p.frozen ? Vec3::Zero() : p.v);
      omega.push_back(p.frozen ? Vec3::Zero() : p.omega);
      radius.push_back(p.radius);
      mass.push_back(m);
      inv_mass.push_back(p.frozen ? 0.0 : 1.0 / m);
      // I = 0.4 m R² (PHYSICS.md §3)
      inv_inertia.push_back(p.frozen || p.rotation_locked ? 0.0 : 1.0 / (0.4 * m * p.radius * p.radius));
      id.push_back(p.id);
    }
    if (pass == 0) n_mobile = x.size();
  }
  force.assign(n, Vec3::Zero());
  torque.assign(n, Vec3::Zero());
}

std::vector<int> Particles::compact(const std::vector<std::uint8_t>& keep) {
  std::vector<int> order, old_to_new(size(), -1);
  std::size_t mobile = 0, first_side = 0;
  for (std::size_t i = 0; i < size(); ++i) {
    if (!keep[i]) continue;
    old_to_new[i] = static_cast<int>(order.size());
    order.push_back(static_cast<int>(i));
    if (i < n_mobile) ++mobile;
    if (i < side_split) ++first_side;
  }
  permute(order);
  n_mobile = mobile;
  side_split = first_side < mobile ? first_side : 0;
  return old_to_new;
}

void Particles::permute(const std::vector<int>& order) {
  apply_order(x, order);
  apply_order(v, order);
  apply_order(omega, order);
  apply_order(force, order);
  apply_order(torque, order);
  apply_order(radius, order);
  apply_order(mass, order);
  apply_order(inv_mass, order);
  apply_order(inv_inertia, order);
  apply_order(id, order);
}

}  // namespace tpms::dem
