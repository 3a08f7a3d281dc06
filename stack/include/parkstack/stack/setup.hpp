#pragma once
// A scenario file and the run configuration it implies: the defaults with the
// file's settings sections applied. Flags are applied on top by the caller.
#include <filesystem>
#include <string>

#include "parkstack/core/scenario.hpp"
#include "parkstack/stack/run_config.hpp"

namespace parkstack::stack {

struct Setup {
  std::string file;  // as given
  core::Scenario scenario;
  RunConfig config;
};

/// Loads and checks the scenario and its settings; throws core::InputError
/// naming the file and the JSON pointer. The run's seed is the scenario's
/// `seed`, else 1.
Setup load_setup(const std::filesystem::path& file, const RunConfig& defaults = {});
/// The same from the text of a scenario in our JSON format; `where` names it in errors.
Setup parse_setup(const std::string& json_text, const std::string& where, const RunConfig& defaults = {});

}  // namespace parkstack::stack
