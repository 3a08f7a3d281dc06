#include "parkstack/stack/setup.hpp"

#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/parameters.hpp"

namespace parkstack::stack {

Setup load_setup(const std::filesystem::path& file, const RunConfig& defaults) {
  scenarios::ScenarioFile loaded = scenarios::load_file(file);
  Setup setup{file.string(), std::move(loaded.scenario), defaults};
  apply_settings(loaded.settings, setup.config, loaded.where);
  check_consistency(setup.config, loaded.where);
  if (setup.scenario.seed) setup.config.seed = *setup.scenario.seed;
  return setup;
}

}  // namespace parkstack::stack
