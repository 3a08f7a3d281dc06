#include "parkstack/stack/setup.hpp"

#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/parameters.hpp"

namespace parkstack::stack {

namespace {

Setup setup_of(scenarios::ScenarioFile loaded, const std::string& file, const RunConfig& defaults) {
  Setup setup{file, std::move(loaded.scenario), defaults};
  apply_settings(loaded.settings, setup.config, loaded.where);
  check_consistency(setup.config, loaded.where);
  if (setup.scenario.seed) setup.config.seed = *setup.scenario.seed;
  return setup;
}

}  // namespace

Setup load_setup(const std::filesystem::path& file, const RunConfig& defaults) {
  return setup_of(scenarios::load_file(file), file.string(), defaults);
}

Setup parse_setup(const std::string& json_text, const std::string& where, const RunConfig& defaults) {
  return setup_of(scenarios::parse_json_file(json_text, where), where, defaults);
}

}  // namespace parkstack::stack
