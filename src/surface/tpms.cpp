#include "surface/tpms.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <numbers>

#include "common/error.hpp"

namespace tpms::surface {
namespace {

using std::cos;
using std::sin;

// f and ∂f/∂x̄, ∂f/∂ȳ, ∂f/∂z̄ in the mapped coordinates (PHYSICS.md §4 table).
double mapped_field(TpmsType type, const Vec3& m, Vec3& g) {
  const double X = m.x(), Y = m.y(), Z = m.z();
  const double sX = sin(X), cX = cos(X), sY = sin(Y), cY = cos(Y), sZ = sin(Z), cZ = cos(Z);
  switch (type) {
    case TpmsType::SchwarzP: g = Vec3(-sX, -sY, -sZ); return cX + cY + cZ;
    case TpmsType::Gyroid:
      g = Vec3(cX * cY - sZ * sX, -sX * sY + cY * cZ, cZ * cX - sY * sZ);
      return sX * cY + sZ * cX + sY * cZ;
    case TpmsType::Diamond:
      g = Vec3(-sX * cY * cZ - cX * sY * sZ, -cX * sY * cZ - sX * cY * sZ, -cX * cY * sZ - sX * sY * cZ);
      return cX * cY * cZ - sX * sY * sZ;
    default: break;
  }
  // Double angles from the single ones: half the trigonometric calls.
  const double s2X = 2 * sX * cX, c2X = 2 * cX * cX - 1, s2Y = 2 * sY * cY, c2Y = 2 * cY * cY - 1;
  const double s2Z = 2 * sZ * cZ, c2Z = 2 * cZ * cZ - 1;
  switch (type) {
    case TpmsType::IWP:
      g = Vec3(2 * (-sX * cY - cZ * sX) + 2 * s2X, 2 * (-cX * sY - sY * cZ) + 2 * s2Y,
               2 * (-sZ * cX - cY * sZ) + 2 * s2Z);
      return 2 * (cX * cY + cZ * cX + cY * cZ) - (c2X + c2Y + c2Z);
    case TpmsType::FRD:
      g = Vec3(-4 * sX * cY * cZ + 2 * s2X * c2Y + 2 * c2Z * s2X, -4 * cX * sY * cZ + 2 * c2X * s2Y + 2 * s2Y * c2Z,
               -4 * cX * cY * sZ + 2 * s2Z * c2X + 2 * c2Y * s2Z);
      return 4 * cX * cY * cZ - (c2X * c2Y + c2Z * c2X + c2Y * c2Z);
    case TpmsType::I2Y:
      g = Vec3(-2 * (2 * c2X * cY * sZ - s2Z * sX * sY + s2Y * cZ * cX) - 2 * s2X * c2Y - 2 * c2Z * s2X,
               -2 * (-s2X * sY * sZ + s2Z * cX * cY + 2 * c2Y * cZ * sX) - 2 * c2X * s2Y - 2 * s2Y * c2Z,
               -2 * (s2X * cY * cZ + 2 * c2Z * cX * sY - s2Y * sZ * sX) - 2 * s2Z * c2X - 2 * c2Y * s2Z);
      return -2 * (s2X * cY * sZ + s2Z * cX * sY + s2Y * cZ * sX) + (c2X * c2Y + c2Z * c2X + c2Y * c2Z);
    default: break;
  }
  throw Error("internal: unhandled TPMS type");
}

struct MappedBounds {
  double gradient;  // max |∇_x̄ f|
  double hessian;   // max ‖∇²_x̄ f‖ (Frobenius, so ≥ the spectral norm)
};

// Maxima over one period from a 48-point grid (finite-difference Hessian), with a 10 %
// margin: the field is a trigonometric polynomial of degree ≤ 2, so the grid misses its
// maxima by a few per cent at most.
MappedBounds grid_bounds(TpmsType type) {
  constexpr int n = 48;
  const double h = 2.0 * std::numbers::pi / n, e = 1e-4;
  MappedBounds b{0.0, 0.0};
  Vec3 g, gp, gm;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 m(i * h, j * h, k * h);
        mapped_field(type, m, g);
        b.gradient = std::max(b.gradient, g.norm());
        double frobenius2 = 0.0;
        for (int axis = 0; axis < 3; ++axis) {
          const Vec3 d = e * Vec3::Unit(axis);
          mapped_field(type, m + d, gp);
          mapped_field(type, m - d, gm);
          frobenius2 += ((gp - gm) / (2 * e)).squaredNorm();
        }
        b.hessian = std::max(b.hessian, std::sqrt(frobenius2));
      }
  return {1.1 * b.gradient, 1.1 * b.hessian};
}

MappedBounds mapped_bounds(TpmsType type) {
  static std::array<std::once_flag, 6> once;
  static std::array<MappedBounds, 6> bounds;
  const int i = static_cast<int>(type);
  std::call_once(once[i], [&] { bounds[i] = grid_bounds(type); });
  return bounds[i];
}

}  // namespace

Tpms::Tpms(TpmsType type, double cell_size) : type_(type), a_(0.5 * cell_size) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) {
    throw Error("cell size must be a positive length, got " + std::to_string(cell_size) + " m");
  }
  const MappedBounds b = mapped_bounds(type);
  const double k = std::numbers::pi / a_;
  lipschitz_ = b.gradient * k;
  hessian_bound_ = b.hessian * k * k;
}

double Tpms::value(const Vec3& x) const {
  Vec3 g;
  return value_and_gradient(x, g);
}

double Tpms::value_and_gradient(const Vec3& x, Vec3& gradient) const {
  const double k = std::numbers::pi / a_;
  const Vec3 mapped = k * (x - Vec3::Constant(a_));
  const double f = mapped_field(type_, mapped, gradient);
  gradient *= k;
  return f;
}

}  // namespace tpms::surface
