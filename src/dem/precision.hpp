#pragma once
// The arithmetic of the pair kernel (docs/DESIGN.md "Precision"): double, or mixed, where each
// sphere–sphere contact's law runs in float on twice the lanes, its geometry (relative
// position, distance, overlap), the integration, the force sums and the walls staying in
// double. A kernel switch like the others: no per-pair branch.
#include <string>

namespace tpms::dem {

enum class Precision { Double, Mixed };
std::string precision_name(Precision p);  // "double" | "mixed"
// Throws Error naming the value and the valid ones.
Precision parse_precision(const std::string& name);

}  // namespace tpms::dem
