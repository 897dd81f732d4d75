#pragma once
// The one 3-vector and 3×3-matrix types of the project (SI units unless a name says otherwise).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tpms {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
}  // namespace tpms
