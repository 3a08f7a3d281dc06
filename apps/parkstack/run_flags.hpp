#pragma once
// The closed-loop flags, one per entry of stack's parameter table: the table
// names them, documents them and bounds them; here they are only registered
// and, when given, applied over the scenario's settings.
#include <optional>
#include <variant>
#include <vector>

#include <CLI/CLI.hpp>

#include "parkstack/scenarios/settings.hpp"
#include "parkstack/stack/run_config.hpp"

namespace parkstack::app {

struct RunFlags {
  std::vector<std::optional<std::variant<double, bool>>> values;  // one per parameter, set when given
  /// The flags given, as a configuration's settings (bench puts them in every configuration).
  std::vector<scenarios::Setting> given() const;
};

void add_run_flags(CLI::App& app, RunFlags& flags);
/// Applies the flags given (range errors name the flag), then checks the whole.
void apply_run_flags(const RunFlags& flags, stack::RunConfig& config);

}  // namespace parkstack::app
