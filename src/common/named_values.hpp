#pragma once
// The names of an enum's values, one table that both directions read: a value's name (configs,
// summaries) and the value of a name, a wrong one an Error that lists the valid names.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "common/error.hpp"

namespace tpms {

template <class E>
struct NamedValue {
  E value;
  const char* name;
  const char* meaning = nullptr;  // shown after the name in the list of valid ones, or nothing
};

template <class E, std::size_t N>
const char* name_of(const std::array<NamedValue<E>, N>& names, E value) {
  for (const NamedValue<E>& n : names)
    if (n.value == value) return n.name;
  return "?";
}

// what: the kind of value, for the error: "unknown <what> 'x' (valid: a, b (meaning))".
template <class E, std::size_t N>
E value_named(const std::array<NamedValue<E>, N>& names, const std::string& name, const char* what) {
  std::string valid;
  for (const NamedValue<E>& n : names) {
    if (name == n.name) return n.value;
    valid += std::string(valid.empty() ? "" : ", ") + n.name + (n.meaning ? std::string(" (") + n.meaning + ")" : "");
  }
  throw Error("unknown " + std::string(what) + " '" + name + "' (valid: " + valid + ")");
}

}  // namespace tpms
