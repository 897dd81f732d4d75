#pragma once
// A TPMS field f(x) of PHYSICS.md §4: f evaluated in the paper's mapping x̄ = π(x − a)/a on a
// cell of edge L = 2a centred on the origin, periodic with period L in every axis.
#include "common/vec3.hpp"
#include "surface/tpms_type.hpp"

namespace tpms::surface {

class Tpms {
 public:
  Tpms(TpmsType type, double cell_size);

  TpmsType type() const { return type_; }
  double cell_size() const { return 2.0 * a_; }
  double half_cell() const { return a_; }

  double value(const Vec3& x) const;
  // f(x) and its analytic gradient ∇f (1/m).
  double value_and_gradient(const Vec3& x, Vec3& gradient) const;
  // An upper bound on |∇f| over all space (1/m): |f(x) − f(y)| ≤ lipschitz()·|x − y|.
  double lipschitz() const { return lipschitz_; }
  // An upper bound on the spectral norm of the Hessian ∇²f over all space (1/m²).
  double hessian_bound() const { return hessian_bound_; }

 private:
  TpmsType type_;
  double a_;
  double lipschitz_;
  double hessian_bound_;
};

}  // namespace tpms::surface
