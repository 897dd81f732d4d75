#include "dem/runaway_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace tpms::dem {

namespace {
double hertz_energy(double e_star, double reff, double overlap) {
  return overlap > 0.0 ? 8.0 / 15.0 * e_star * std::sqrt(reff) * std::pow(overlap, 2.5) : 0.0;
}
}  // namespace

double rotation_reach(const EngineState& s) {
  const Vec3& c = s.config.rotation.centre;
  double reach = 0.0;
  if (const std::optional<RemovalBox>& box = s.config.removal_box) {
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 q((corner & 1) ? box->hi.x() : box->lo.x(), (corner & 2) ? box->hi.y() : box->lo.y(),
                   (corner & 4) ? box->hi.z() : box->lo.z());
      reach = std::max(reach, (q - c).norm());
    }
    return reach;
  }
  for (const Vec3& x : s.particles.x) reach = std::max(reach, (x - c).norm());
  return reach;
}

double runaway_speed(const EngineState& s) {
  const std::optional<RemovalBox>& box = s.config.removal_box;
  const Particles& p = s.particles;
  const std::size_t n_mobile = p.mobile_count();
  if (n_mobile == 0) return std::numeric_limits<double>::infinity();
  const Vibration& vibration = s.config.vibration;
  const Rotation& rotation = s.config.rotation;
  const double reach = rotation.active() ? rotation_reach(s) : 0.0, rate = rotation.max_rate();
  const double g = s.config.gravity.norm() + (vibration.active() ? vibration.peak_acceleration() : 0.0) +
                   (rotation.active() ? (rate * rate + rotation.max_angular_acceleration()) * reach : 0.0);
  const double wall_kick =
      (vibration.active() ? 2.0 * vibration.peak_speed() : 0.0) + (rotation.active() ? 2.0 * rate * reach : 0.0);
  if (g > 0.0 && !box) return std::numeric_limits<double>::infinity();
  double v2 = 0.0, r_max = 0.0, m_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n_mobile; ++i) {
    v2 = std::max(v2, p.v[i].squaredNorm());
    r_max = std::max(r_max, p.radius[i]);
    m_min = std::min(m_min, p.mass[i]);
  }
  std::vector<double> elastic(n_mobile, 0.0);
  const PairList& L = s.pairs;
  for (std::size_t k = 0; k < L.size(); ++k) {
    const int i = L.first[k], j = L.second[k];
    const double overlap = p.radius[i] + p.radius[j] - s.image(Vec3(p.x[i] - p.x[j])).norm();
    const double reff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
    const double e = hertz_energy(s.law.e_star, reff, overlap);
    elastic[i] += e;
    if (j < static_cast<int>(n_mobile)) elastic[j] += e;
  }
  const WallContactList& W = s.wall_contacts;
  for (std::size_t k = 0; k < W.size(); ++k)
    elastic[W.particle[k]] += hertz_energy(s.law.e_star, p.radius[W.particle[k]], W.overlap[k]);
  const double stored = *std::max_element(elastic.begin(), elastic.end());
  const double reff = 0.5 * r_max, pull = s.config.max_overlap_fraction * r_max;
  const double cohesive = 12.0 * s.law.cohesion * std::numbers::pi * reff * pull * pull;
  const double drop = box ? (box->hi - box->lo).norm() : 0.0;
  return kRunawayFactor * std::sqrt(v2 + 2.0 * g * drop + wall_kick * wall_kick + 2.0 * (stored + cohesive) / m_min);
}

}  // namespace tpms::dem
