#pragma once
// The key table: every key of a scene config declared once (docs/DESIGN.md, "How to add a
// configuration key"). A declaration gives the table and name, the value's kind and unit,
// whether it is required (else its default is SceneConfig{}'s), its allowed range, its
// command-line option and help, and how it is read from and written into a SceneConfig.
// Reading (read.cpp), checking (validate.cpp), writing (write.cpp) and the command-line
// options (tools/config_options.cpp) all walk this table.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "config/scene_config.hpp"

namespace tpms::config {

enum class Kind {
  Number,        // a TOML number (times in s, rates in their unit)
  Integer,       // a TOML integer
  Bool,          // true or false
  Text,          // a string: a name from a list, a path
  Length,        // a string with a unit ("45um") or a bare number in millimetres; metres inside
  Direction,     // "[hkl]" or three numbers, made unit (parse_direction)
  Tilt,          // [[t, degrees], ...] or "t:deg,t:deg" (parse_tilt)
  Lengths,       // a non-empty array of lengths
  Numbers,       // a non-empty array of numbers
  NumberOrWord,  // a number in the key's range, or its one word in quotes (Key::word; get_text gives
                 // the word when it holds, set_text sets it)
};

// An interval of allowed values; a bound that is not given is infinite.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;
  std::string text() const;  // "> 0", ">= 1", "> 0 and <= 0.63", "a finite number"
};
Range above(double lo);     // > lo
Range at_least(double lo);  // >= lo
Range between(double lo, double hi, bool lo_open, bool hi_open);

struct Key {
  const char* table;
  const char* name;
  Kind kind;
  const char* unit = "";    // in messages and help ("s", "Hz", "g", "rpm", "kJ/m^3"; lengths: m)
  bool required = false;    // else absent means the default (SceneConfig{}'s value)
  const char* option = "";  // command-line option, without "--" ("" for none but --set)
  const char* help = "";
  // The allowed values of a number; checked where the key is read and, when `always` (the
  // key always holds a value, not only when given), again by validate().
  bool has_range = false;
  Range range;
  bool always = true;
  double scale = 1.0;     // a Number's value inside = its TOML value × scale (kJ/m³ → J/m³)
  const char* word = "";  // NumberOrWord: the word allowed instead of a number
  // Another key of the table that a setting of this one removes (one of two ways to say a thing).
  const char* replaces = "";
  // Read by its table's group (read.cpp: a cell's TPMS or part keys), not key by key.
  bool by_group = false;
  // How the key is read and written. A key of a group (the cell's TPMS or part keys, the bed's
  // sizes) has none of these: its group reads it (read.cpp) and `write` writes it.
  double (*get_number)(const SceneConfig&) = nullptr;  // Number, Length
  void (*set_number)(SceneConfig&, double) = nullptr;
  std::int64_t (*get_integer)(const SceneConfig&) = nullptr;
  void (*set_integer)(SceneConfig&, std::int64_t) = nullptr;
  bool (*get_bool)(const SceneConfig&) = nullptr;
  void (*set_bool)(SceneConfig&, bool) = nullptr;
  // Text, Direction, Tilt: the text as written (without quotes) and as read (`what` names the
  // key or option in a parse error).
  std::string (*get_text)(const SceneConfig&) = nullptr;
  void (*set_text)(SceneConfig&, const std::string& text, const std::string& what) = nullptr;
  // Whether to_toml writes the key (default: always), and, for a key written its own way, the
  // lines it writes.
  bool (*written)(const SceneConfig&) = nullptr;
  std::string (*write)(const SceneConfig&) = nullptr;

  std::string path() const { return std::string(table) + "." + name; }
  bool plain() const { return get_number || get_integer || get_bool || get_text; }
  // A NumberOrWord key holding its word: the value is written as "word".
  bool holds_word(const SceneConfig& c) const { return kind == Kind::NumberOrWord && !get_text(c).empty(); }
  // The value as a message shows it, with its unit: "-5 Hz", "1e-05 m", "true".
  std::string value_text(const SceneConfig& c) const;
};

// The tables in the order a config holds them, and every key in table order.
const std::vector<const char*>& tables();
const std::vector<Key>& keys();
// The key "table.name", or nullptr.
const Key* find_key(const std::string& path);

}  // namespace tpms::config
