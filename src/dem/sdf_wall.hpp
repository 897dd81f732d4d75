#pragma once
// The SDF wall (PHYSICS.md §5.4): the shell solid as the surface library's narrow-band grid, with
// a constant offset added to its distance (φ = φ_grid + offset; the pipeline uses the
// particle radius, so the wall stands where trapped spheres touched the frozen wall).
#include <memory>

#include "dem/wall_field.hpp"
#include "surface/sdf_grid.hpp"

namespace tpms::dem {

class SdfWall final : public WallField {
 public:
  SdfWall(std::shared_ptr<const surface::SdfGrid> grid, double offset, std::string name);
  std::unique_ptr<WallSampler> sampler() const override;
  double reach() const override;  // half width + offset: beyond it the grid knows nothing
  std::string description() const override;

 private:
  std::shared_ptr<const surface::SdfGrid> grid_;
  double offset_;
  std::string name_;
};

}  // namespace tpms::dem
