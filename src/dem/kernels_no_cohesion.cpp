// The sixteen compiled kernels without cohesion (kernel_family.hpp).
#include "dem/kernel_family.hpp"

namespace tpms::dem {

template std::unique_ptr<ForceKernel> make_kernel_of<NoCohesion>(bool, bool, bool, Precision);

}  // namespace tpms::dem
