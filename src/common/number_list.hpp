#pragma once
// Comma-separated lists of numbers from the command line ("0,20,35", "1,2,3"): each item
// checked against what it may be, and named with the list in a one-line error.
#include <cstdint>
#include <string>
#include <vector>

namespace tpms {

struct ListItem {
  std::string noun;       // what one item is, for errors: "a cohesion energy density >= 0 (kJ/m^3)"
  double min = 0.0;       // the least value allowed
  bool min_open = false;  // min itself not allowed
  double max = 1e300;     // the largest value allowed
  bool distinct = false;  // no value twice
  bool non_empty = true;  // an empty list is an error
};

// The items of list (empty items skipped). what: how errors start, "--kc list" or "--frozen-types".
std::vector<std::string> split_list(const std::string& list);
std::vector<double> number_list(const std::string& list, const std::string& what, const ListItem& item);
// Whole numbers in decimal (no exponent, no fraction), read exactly as integers.
std::vector<std::int64_t> integer_list(const std::string& list, const std::string& what, const ListItem& item);

}  // namespace tpms
