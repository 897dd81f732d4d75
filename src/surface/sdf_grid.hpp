#pragma once
// A narrow-band signed-distance grid (OpenVDB) of a closed triangle mesh: the wall the DEM
// sees with --wall sdf. Distance is positive outside the solid; the API is in metres, the
// stored grid (.vdb) in millimetres.
#include <filesystem>
#include <memory>
#include <string>

#include "common/vec3.hpp"
#include "surface/triangle_mesh.hpp"

namespace tpms::surface {

struct SdfSample {
  double distance;  // trilinear interpolation of the voxel values (m)
  Vec3 normal;      // unit gradient, pointing away from the solid: central differences at
                    // the voxel corners, interpolated trilinearly (continuous)
  bool in_band;     // false: a corner voxel lies outside the narrow band; then distance is
                    // ±half_width (the sign tells the side) and normal is zero
};

class SdfGrid {
 public:
  // half_width: the band reaches this far (m) on both sides of the surface.
  static SdfGrid from_mesh(const TriangleMesh& mesh, double voxel_size, double half_width);
  static SdfGrid read(const std::filesystem::path& path);  // throws Error if it is not one
  void write(const std::filesystem::path& path, const std::string& description) const;

  // The surface where the interpolated distance equals level (m; negative: inside the solid),
  // OpenVDB's dual-contouring of the voxel values (quads split into two triangles), in metres,
  // oriented outward.
  TriangleMesh isosurface(double level) const;

  double voxel_size() const;
  double half_width() const;
  std::size_t active_voxels() const;
  std::size_t memory_bytes() const;

  // One accessor per thread: it caches tree nodes and must not be shared.
  class Accessor {
   public:
    ~Accessor();
    Accessor(Accessor&&) noexcept;
    SdfSample sample(const Vec3& x);

   private:
    friend class SdfGrid;
    struct Impl;
    explicit Accessor(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
  };
  Accessor accessor() const;

 private:
  struct Impl;
  explicit SdfGrid(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

}  // namespace tpms::surface
