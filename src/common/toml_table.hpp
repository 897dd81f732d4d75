#pragma once
// One table of a TOML document, read key by key: typed getters that name the key (or the
// command-line option that set it) in their one-line errors, and the check that nothing was
// left unread (an unknown key is an error, so a typo never falls back to a default).
#include <toml++/toml.h>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"

namespace tpms {

class TomlTable {
 public:
  // The table `name` of root; missing and required: an error. `source` prefixes every error
  // (the file); `options` names, for "table.key", the command-line option that set the key,
  // which then stands in its errors instead of the key (and without the source).
  TomlTable(const toml::table& root, std::string name, std::string source, bool required = true,
            const std::map<std::string, std::string>* options = nullptr);

  const std::string& name() const { return name_; }
  std::string key(const std::string& k) const { return name_ + "." + k; }
  // The key as a message names it: its option ("--steps") where one set it, else "run.steps".
  std::string what(const std::string& k) const;
  bool from_option(const std::string& k) const;
  bool has(const std::string& k) const { return table_ && table_->get(k) != nullptr; }

  // An error naming the source (not for a key that an option set).
  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail(const std::string& k, const std::string& message) const;
  // "<what> = <value> is not allowed (allowed: ...)", or for an option
  // "--steps 0 is not allowed (run.steps = 0; allowed: ...)".
  [[noreturn]] void not_allowed(const std::string& k, const std::string& value, const std::string& allowed) const;

  // The getters mark the key as read; a missing key is an error when required, else nullopt.
  const toml::node* find(const std::string& k, bool required);
  std::optional<double> number(const std::string& k, bool required);
  std::optional<std::int64_t> integer(const std::string& k, bool required);
  std::optional<bool> boolean(const std::string& k, bool required);
  std::optional<std::string> text(const std::string& k, bool required);
  // A string with a unit ("45um"), or a bare number in millimetres; metres.
  std::optional<double> length(const std::string& k, bool required);
  // A non-empty array of lengths (strings with a unit, or bare numbers in millimetres) or of numbers.
  std::vector<double> lengths(const std::string& k) { return array(k, true); }
  std::vector<double> numbers(const std::string& k) { return array(k, false); }
  // The text of a string, or of an array of numbers as "[a, b, c]" (a direction, a tilt).
  std::optional<std::string> text_or_numbers(const std::string& k, bool required, const std::string& allowed);
  // An array of [a, b] number pairs; an error naming `allowed` otherwise.
  std::optional<std::vector<std::pair<double, double>>> pairs(const std::string& k, const std::string& allowed);

  // Runs parse(); an Error it throws comes back naming the key: "<what>: <message>".
  template <class F>
  auto convert(const std::string& k, F parse) const {
    try {
      return parse();
    } catch (const Error& e) {
      fail(k, what(k) + ": " + e.what());
    }
  }

  void reject_unknown() const;

 private:
  std::vector<double> array(const std::string& k, bool lengths);
  // The value of a key whose node passes `is`; otherwise an error "<what> must be <must_be>".
  template <class T>
  std::optional<T> typed(const std::string& k, bool required, bool (toml::node::*is)() const noexcept,
                         const char* must_be);

  std::string name_, source_;
  const toml::table* table_ = nullptr;
  const std::map<std::string, std::string>* options_ = nullptr;
  std::set<std::string> seen_;
};

// A TOML document from text; a syntax error names source and line.
toml::table parse_toml(const std::string& text, const std::string& source);

}  // namespace tpms
