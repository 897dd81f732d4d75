#pragma once
// A wall as a contact partner (docs/DESIGN.md "The engine"): a static solid of infinite radius and
// mass seen through its signed distance φ (positive outside the solid) and unit normal, so
// the same contact law serves an SDF grid and an analytic plane.
#include <memory>
#include <string>

#include "common/vec3.hpp"

namespace tpms::dem {

struct WallSample {
  double distance;  // φ (m), positive outside the solid
  Vec3 normal;      // unit, pointing away from the solid; zero when !resolved
  bool resolved;    // false: farther than reach() from the surface; then distance is ±reach()
};

// Not thread-safe: one sampler per thread (an OpenVDB accessor caches tree nodes).
class WallSampler {
 public:
  virtual ~WallSampler() = default;
  virtual WallSample sample(const Vec3& x) = 0;
};

class WallField {
 public:
  virtual ~WallField() = default;
  virtual std::unique_ptr<WallSampler> sampler() const = 0;
  // |φ| up to which samples are resolved (m); a sphere of radius R is seen touching the wall
  // only if R + skin < reach(), checked when a simulation starts.
  virtual double reach() const = 0;
  // One line naming the wall, recorded in checkpoints so a restart can check it got the same.
  virtual std::string description() const = 0;
};

}  // namespace tpms::dem
