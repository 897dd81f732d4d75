#include "dem/sdf_wall.hpp"

#include <cmath>
#include <cstdio>

#include "common/error.hpp"

namespace tpms::dem {

namespace {
class SdfSampler final : public WallSampler {
 public:
  SdfSampler(surface::SdfGrid::Accessor accessor, double offset, double reach)
      : accessor_(std::move(accessor)), offset_(offset), reach_(reach) {}
  WallSample sample(const Vec3& x) override {
    const surface::SdfSample s = accessor_.sample(x);
    if (!s.in_band) return {s.distance > 0.0 ? reach_ : -reach_, Vec3::Zero(), false};
    return {s.distance + offset_, s.normal, true};
  }

 private:
  surface::SdfGrid::Accessor accessor_;
  double offset_, reach_;
};
}  // namespace

SdfWall::SdfWall(std::shared_ptr<const surface::SdfGrid> grid, double offset, std::string name)
    : grid_(std::move(grid)), offset_(offset), name_(std::move(name)) {
  if (!grid_) throw Error("an SDF wall needs a grid");
  if (!std::isfinite(offset_)) throw Error("the SDF wall offset must be finite");
}

std::unique_ptr<WallSampler> SdfWall::sampler() const {
  return std::make_unique<SdfSampler>(grid_->accessor(), offset_, reach());
}

double SdfWall::reach() const { return grid_->half_width() + offset_; }

std::string SdfWall::description() const {
  char numbers[120];
  std::snprintf(numbers, sizeof numbers, "voxel %.17g m, band %.17g m, offset %.17g m", grid_->voxel_size(),
                grid_->half_width(), offset_);
  return "SDF grid '" + name_ + "', " + numbers;
}

}  // namespace tpms::dem
