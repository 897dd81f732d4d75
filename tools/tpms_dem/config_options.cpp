#include "config_options.hpp"

#include "common/number_text.hpp"

namespace tpms::cli {

// Each option's callback runs as the option is parsed, so the settings keep the order they were
// typed in (a later setting of a key wins, as in a file read top to bottom).
void ConfigOptions::add(CLI::App& app, const std::function<bool(const config::Key&)>& wanted) {
  auto settings = settings_;
  app.add_option_function<std::string>(
         "--set", [settings](const std::string& item) { settings->push_back(config::parse_set(item)); },
         "set a config key, table.key=value (repeatable), e.g. --set run.steps=1000 --set cell.type=gyroid")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->trigger_on_parse();
  for (const config::Key& k : config::keys()) {
    if (!*k.option || !wanted(k)) continue;
    const std::string option = std::string("--") + k.option, key = k.path();
    const auto add_setting = [settings, key, option](const std::string& value) {
      settings->push_back({key, value, option});
    };
    // Numbers and true/false are read by CLI11, so its own message names a malformed one.
    CLI::Option* o = nullptr;
    if (k.kind == config::Kind::Number)
      o = app.add_option_function<double>(
          option, [add_setting](double v) { add_setting(exact(v)); }, k.help);
    else if (k.kind == config::Kind::Integer)
      o = app.add_option_function<long long>(
          option, [add_setting](long long v) { add_setting(std::to_string(v)); }, k.help);
    else if (k.kind == config::Kind::Bool)
      o = app.add_option_function<bool>(
          option, [add_setting](bool v) { add_setting(v ? "true" : "false"); }, k.help);
    else o = app.add_option_function<std::string>(option, add_setting, k.help);
    o->trigger_on_parse();
  }
}

config::Settings ConfigOptions::settings_except(const std::vector<std::string>& keys) const {
  config::Settings out;
  for (const config::Setting& s : *settings_)
    if (std::find(keys.begin(), keys.end(), s.key) == keys.end()) out.push_back(s);
  return out;
}

bool run_key(const config::Key& k) {
  const std::string table = k.table;
  return table == "material" || table == "run" || table == "protocol";
}

bool run_key_but_kc(const config::Key& k) { return run_key(k) && k.path() != "material.cohesion_kJ_per_m3"; }

}  // namespace tpms::cli
