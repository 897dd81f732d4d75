#include "dem/precision.hpp"

#include "common/named_values.hpp"

namespace tpms::dem {

namespace {
constexpr std::array<NamedValue<Precision>, 2> kPrecisions = {
    {{Precision::Double, "double", "every operation in double"},
     {Precision::Mixed, "mixed", "each contact's law in float on twice the lanes, sums and integration in double"}}};
}  // namespace

std::string precision_name(Precision p) { return name_of(kPrecisions, p); }
Precision parse_precision(const std::string& name) { return value_named(kPrecisions, name, "precision"); }

}  // namespace tpms::dem
