#pragma once
// The command-line side of the key table (config/keys.hpp): `--set table.key=value` on every
// subcommand that reads a config, and the short option of each key (`--steps`, `--kc`, ...)
// with the key's own help. What the user gave becomes config::Settings, which the config
// reader lays over the file or the scene's config (config::with_settings).
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>

#include "config/keys.hpp"

namespace tpms::cli {

class ConfigOptions {
 public:
  // Adds --set and the options of the keys `wanted` accepts.
  void add(CLI::App& app, const std::function<bool(const config::Key&)>& wanted);
  const config::Settings& settings() const { return *settings_; }
  // The settings other than those of the given keys (for "only --steps may be given").
  config::Settings settings_except(const std::vector<std::string>& keys) const;

 private:
  std::shared_ptr<config::Settings> settings_ = std::make_shared<config::Settings>();
};

// The options of the run, material and protocol keys (evacuate, export; sweep without --kc).
bool run_key(const config::Key& k);
bool run_key_but_kc(const config::Key& k);

}  // namespace tpms::cli
