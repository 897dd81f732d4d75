#include "common/toml_table.hpp"

#include "common/number_text.hpp"
#include "common/units.hpp"

namespace tpms {

TomlTable::TomlTable(const toml::table& root, std::string name, std::string source, bool required,
                     const std::map<std::string, std::string>* options)
    : name_(std::move(name)), source_(std::move(source)), options_(options) {
  const toml::node* node = root.get(name_);
  if (!node) {
    if (required) fail("missing table [" + name_ + "]");
    return;
  }
  if (!node->is_table()) fail("[" + name_ + "] must be a table");
  table_ = node->as_table();
}

std::string TomlTable::what(const std::string& k) const {
  if (options_)
    if (const auto it = options_->find(key(k)); it != options_->end()) return it->second;
  return key(k);
}

bool TomlTable::from_option(const std::string& k) const { return options_ && options_->count(key(k)); }

void TomlTable::fail(const std::string& message) const { throw Error(source_ + ": " + message); }

void TomlTable::fail(const std::string& k, const std::string& message) const {
  if (from_option(k)) throw Error(message);
  fail(message);
}

void TomlTable::not_allowed(const std::string& k, const std::string& value, const std::string& allowed) const {
  if (!from_option(k)) fail(key(k) + " = " + value + " is not allowed (allowed: " + allowed + ")");
  const std::string option = what(k);
  const bool set = option.rfind("--set ", 0) == 0;
  throw Error(option + (set ? "=" : " ") + value + " is not allowed (" + (set ? "" : key(k) + " = " + value + "; ") +
              "allowed: " + allowed + ")");
}

const toml::node* TomlTable::find(const std::string& k, bool required) {
  seen_.insert(k);
  const toml::node* n = table_ ? table_->get(k) : nullptr;
  if (!n && required) fail("missing key " + key(k));
  return n;
}

template <class T>
std::optional<T> TomlTable::typed(const std::string& k, bool required, bool (toml::node::*is)() const noexcept,
                                  const char* must_be) {
  const toml::node* n = find(k, required);
  if (!n) return std::nullopt;
  // value<T>() is empty for an integer a double cannot hold exactly (beyond 2^53).
  if (const auto v = n->value<T>(); v && (n->*is)()) return *v;
  fail(k, what(k) + " must be " + must_be);
}

std::optional<double> TomlTable::number(const std::string& k, bool required) {
  return typed<double>(k, required, &toml::node::is_number, "a number");
}

std::optional<std::int64_t> TomlTable::integer(const std::string& k, bool required) {
  return typed<std::int64_t>(k, required, &toml::node::is_integer, "an integer");
}

std::optional<bool> TomlTable::boolean(const std::string& k, bool required) {
  return typed<bool>(k, required, &toml::node::is_boolean, "true or false");
}

std::optional<std::string> TomlTable::text(const std::string& k, bool required) {
  return typed<std::string>(k, required, &toml::node::is_string, "a string");
}

std::optional<double> TomlTable::length(const std::string& k, bool required) {
  const toml::node* n = find(k, required);
  if (!n) return std::nullopt;
  try {
    if (n->is_string()) return parse_length(*n->value<std::string>(), what(k));
    if (const auto v = n->value<double>(); v && (n->is_floating_point() || n->is_integer())) return *v * 1e-3;
  } catch (const Error& e) {
    fail(k, e.what());
  }
  fail(k, what(k) + " must be a length such as \"45um\" or \"1.35mm\"");
}

std::optional<std::string> TomlTable::text_or_numbers(const std::string& k, bool required, const std::string& allowed) {
  const toml::node* n = find(k, required);
  if (!n) return std::nullopt;
  if (n->is_string()) return *n->value<std::string>();
  if (const toml::array* a = n->as_array(); a && !a->empty()) {
    std::string text = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      const auto d = (*a)[i].value<double>();
      if (!d || !((*a)[i].is_floating_point() || (*a)[i].is_integer())) break;
      text += (i ? ", " : "") + exact(*d);
      if (i + 1 == a->size()) return text + "]";
    }
  }
  fail(k, what(k) + " must be " + allowed);
}

std::optional<std::vector<std::pair<double, double>>> TomlTable::pairs(const std::string& k,
                                                                       const std::string& allowed) {
  const toml::node* n = find(k, false);
  if (!n) return std::nullopt;
  std::vector<std::pair<double, double>> out;
  if (const toml::array* a = n->as_array(); a && !a->empty()) {
    for (const toml::node& item : *a) {
      const toml::array* pair = item.as_array();
      if (!pair || pair->size() != 2 || !(*pair)[0].value<double>() || !(*pair)[1].value<double>()) break;
      out.emplace_back(*(*pair)[0].value<double>(), *(*pair)[1].value<double>());
    }
    if (out.size() == a->size()) return out;
  }
  fail(k, what(k) + " must be " + allowed);
}

std::vector<double> TomlTable::array(const std::string& k, bool lengths) {
  const toml::node* n = find(k, true);
  const std::string what_it_is =
      lengths ? "a list of lengths such as [\"15um\", \"30um\"]" : "a list of numbers such as [0.4, 0.6]";
  const toml::array* a = n->as_array();
  if (!a || a->empty()) fail(k, what(k) + " must be " + what_it_is);
  std::vector<double> values;
  for (const toml::node& item : *a) {
    if (lengths && item.is_string()) {
      values.push_back(convert(k, [&] { return parse_length(*item.value<std::string>(), key(k)); }));
    } else if (const auto v = item.value<double>(); v && (item.is_floating_point() || item.is_integer())) {
      values.push_back(*v * (lengths ? 1e-3 : 1.0));
    } else {
      fail(k, what(k) + " must be " + what_it_is);
    }
  }
  return values;
}

void TomlTable::reject_unknown() const {
  if (!table_) return;
  for (const auto& [k, v] : *table_)
    if (!seen_.count(std::string(k.str()))) fail("unknown key " + key(std::string(k.str())));
}

toml::table parse_toml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw Error(source + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
}

}  // namespace tpms
