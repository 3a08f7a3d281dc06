#pragma once
// The one table of closed-loop settings: each entry names a member of
// RunConfig, its section and key in a scenario file, its command-line flag,
// unit, range and a one-line doc. The scenario loader's settings, the CLI
// flags, the schema's settings sections and `parkstack params` all come from
// it; a test holds scenarios/scenario.schema.json to it.
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "parkstack/scenarios/settings.hpp"
#include "parkstack/stack/run_config.hpp"

namespace parkstack::stack {

struct Parameter {
  std::string_view section;  // scenarios::kSettingsSections
  std::string_view key;      // the key in that section, with its unit suffix
  std::string_view flag;     // the command-line flag, without "--"
  std::string_view unit;     // "m", "s", "m/s", "rad/s", ... ("" for none)
  std::string_view doc;      // one line
  // Numbers: min < v (or min <= v when min_inclusive) and v <= max.
  double min = 0.0;
  double max = 0.0;
  bool min_inclusive = true;
  double& (*number)(RunConfig&) = nullptr;  // exactly one of number / boolean is set
  bool& (*boolean)(RunConfig&) = nullptr;
  bool whole = false;  // a count: the number must be an integer

  bool is_boolean() const { return boolean != nullptr; }
  std::string scenario_pointer() const { return "/" + std::string(section) + "/" + std::string(key); }
  std::string flag_name() const { return "--" + std::string(flag); }
  /// "(0, 5] m/s" or "true | false".
  std::string range_text() const;
};

/// Every settable closed-loop parameter, in table order.
std::span<const Parameter> parameters();
const Parameter* find_parameter(std::string_view section, std::string_view key);

/// Sets the member from a value after checking its type and range. On error
/// throws core::InputError(where, field, problem).
void set_parameter(const Parameter& p, RunConfig& config, const std::variant<double, bool>& value,
                   const std::string& where, const std::string& field);

/// Applies a scenario file's settings; unknown keys and values out of range are
/// errors naming the file and the JSON pointer.
void apply_settings(const std::vector<scenarios::Setting>& settings, RunConfig& config, const std::string& where);

/// The JSON Schema of one settings section, generated from the table (what
/// scenarios/scenario.schema.json must hold under properties/<section>).
std::string section_schema_json(std::string_view section);

/// The current value of every parameter, as JSON text {"section": {"key": value}}.
std::string parameters_json(const RunConfig& config);

}  // namespace parkstack::stack
