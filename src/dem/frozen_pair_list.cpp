#include "dem/frozen_pair_list.hpp"

#include <cmath>

namespace tpms::dem {

void FrozenPairList::build(const Particles& p, const CellGrid& grid, double skin) {
  first.clear();
  second.clear();
  reff.clear();
  sqrt_meff.clear();
  for (int i = static_cast<int>(p.mobile_count()); i < static_cast<int>(p.size()); ++i) {
    grid.for_each_near(i, [&](int j) {
      if (j <= i) return;
      const double cut = p.radius[i] + p.radius[j] + skin;
      if ((p.x[i] - p.x[j]).squaredNorm() >= cut * cut) return;
      first.push_back(i);
      second.push_back(j);
      reff.push_back(p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]));
      sqrt_meff.push_back(std::sqrt(p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j])));
    });
  }
  force.assign(first.size(), Vec3::Zero());
}

}  // namespace tpms::dem
