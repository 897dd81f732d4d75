#include "common/number_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "common/error.hpp"

namespace tpms {

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<double> number_list(const std::string& list, const std::string& what, const ListItem& item) {
  std::vector<double> values;
  for (const std::string& k : split_list(list)) {
    char* end = nullptr;
    const double v = std::strtod(k.c_str(), &end);
    const bool ok = end != k.c_str() && *end == '\0' && std::isfinite(v) &&
                    (item.min_open ? v > item.min : v >= item.min) && (!item.integer || v == std::floor(v));
    if (!ok) throw Error(what + ": '" + k + "' is not " + item.noun);
    if (item.distinct && std::find(values.begin(), values.end(), v) != values.end())
      throw Error(what + ": '" + k + "' is given twice");
    values.push_back(v);
  }
  if (values.empty() && item.non_empty)
    throw Error(what + ": '" + list + "' is empty (allowed: one or more, each " + item.noun + ")");
  return values;
}

}  // namespace tpms
