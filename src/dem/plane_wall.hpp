#pragma once
// An analytic plane wall: the solid is the half space behind the plane. The benchmark box
// (LIGGGHTS `wall/gran primitive` planes) and the tests' reference wall.
#include "dem/wall_field.hpp"

namespace tpms::dem {

class PlaneWall final : public WallField {
 public:
  // point: on the plane; normal: points out of the solid (normalised here).
  PlaneWall(const Vec3& point, const Vec3& normal);
  std::unique_ptr<WallSampler> sampler() const override;
  double reach() const override;
  std::string description() const override;

 private:
  Vec3 point_, normal_;
};

}  // namespace tpms::dem
