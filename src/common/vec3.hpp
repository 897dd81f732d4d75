#pragma once
// The one 3-vector type of the project (SI units unless a name says otherwise).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tpms {
using Vec3 = Eigen::Vector3d;
}
