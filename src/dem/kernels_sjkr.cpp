// The sixteen compiled kernels with SJKR cohesion, the Coulomb cap seeing the Hertz force (kernel_family.hpp).
#include "dem/kernel_family.hpp"

namespace tpms::dem {

template std::unique_ptr<ForceKernel> make_kernel_of<SjkrCohesion>(bool, bool, bool, Precision);

}  // namespace tpms::dem
