#pragma once
// Lengths on the command line: a number with an optional unit suffix (m, cm, mm, um, µm).
// A bare number is read in millimetres, the unit of the STL files the project writes.
#include <string>

namespace tpms {

// Returns the length in metres; throws Error naming `what` and the bad text otherwise.
double parse_length(const std::string& text, const std::string& what);

}  // namespace tpms
