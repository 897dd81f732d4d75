#include "dem/plane_wall.hpp"

#include <cstdio>
#include <limits>

#include "common/error.hpp"

namespace tpms::dem {

namespace {
class PlaneSampler final : public WallSampler {
 public:
  PlaneSampler(const Vec3& p, const Vec3& n) : p_(p), n_(n) {}
  WallSample sample(const Vec3& x) override { return {(x - p_).dot(n_), n_, true}; }

 private:
  Vec3 p_, n_;
};
}  // namespace

PlaneWall::PlaneWall(const Vec3& point, const Vec3& normal) : point_(point) {
  const double length = normal.norm();
  if (!(length > 0.0) || !point.allFinite() || !std::isfinite(length))
    throw Error("a plane wall needs a finite point and a non-zero normal");
  normal_ = normal / length;
}

std::unique_ptr<WallSampler> PlaneWall::sampler() const { return std::make_unique<PlaneSampler>(point_, normal_); }

double PlaneWall::reach() const { return std::numeric_limits<double>::infinity(); }

std::string PlaneWall::description() const {
  char text[200];
  std::snprintf(text, sizeof text, "plane through (%.17g, %.17g, %.17g) m, normal (%.17g, %.17g, %.17g)", point_.x(),
                point_.y(), point_.z(), normal_.x(), normal_.y(), normal_.z());
  return text;
}

}  // namespace tpms::dem
