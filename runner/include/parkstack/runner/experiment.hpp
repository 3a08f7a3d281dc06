#pragma once
// An experiment: scenarios x configurations x seeds, in mode plan (the
// planner alone, the paper's Monte Carlo) or run (plan, check and drive in
// closed loop). Given by an experiment file (runner/README.md, and its schema
// experiment.schema.json) or built from command-line flags.
#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "parkstack/planner/planner_settings.hpp"
#include "parkstack/scenarios/settings.hpp"
#include "parkstack/stack/run_config.hpp"

namespace parkstack::runner {

enum class Mode { plan, run };
const char* to_string(Mode mode);

/// A scenario file, or a generator whose every run draws its own scenario from the run's seed.
struct ScenarioSource {
  std::string name;       // in every output: the file's stem (or the scenario's name), or the generator's name
  std::string file;       // empty for a generator
  std::string generator;  // a name of scenarios::generators(); empty for a file
};

/// The generators a ScenarioSource may name.
std::vector<std::string> generator_names();

/// A configuration: settings applied over each scenario's own, as a scenario
/// file's sections would be (the planner's, then the closed-loop table's).
struct Configuration {
  std::string name;
  std::vector<planner::GivenSetting> planner;  // its planner section, in order (planner_settings.hpp)
  std::vector<scenarios::Setting> settings;  // controller, imperfections, simulation, tracking
  std::string where;                         // the file, for errors
  std::string pointer;                       // its JSON pointer there, e.g. /configurations/2
};

struct Experiment {
  std::string name = "bench";
  Mode mode = Mode::plan;
  int runs = 100;                  // seeds per scenario and configuration
  std::uint64_t first_seed = 1;    // run i uses first_seed + i
  std::vector<ScenarioSource> scenarios;
  std::vector<Configuration> configurations;
};

/// Reads an experiment file (JSON). Scenario paths and globs are relative to
/// the file's folder. Errors: core::InputError naming the file and the JSON pointer.
Experiment load_experiment(const std::filesystem::path& file);
/// The same, from text already read; `file` names it and its folder is where
/// relative scenario paths start.
Experiment parse_experiment(const std::string& text, const std::filesystem::path& file);

/// Scenario arguments of the command line: files, globs, or generator names.
std::vector<ScenarioSource> scenario_sources(const std::vector<std::string>& args, const std::filesystem::path& base,
                                             const std::string& where);

/// One configuration object, as in an experiment file's `configurations` (its
/// name optional): the Python bindings' options. Errors name `where` and the pointer.
Configuration parse_configuration(const std::string& json_text, const std::string& where);

/// Applies a configuration over a scenario's configuration; errors name the
/// experiment file and the setting's JSON pointer. Mode::run is a closed-loop run's,
/// as `parkstack run` plans: the quality mode with the Accelerated RRT* unless
/// "quality" says otherwise, and the closed loop's deterministic budget
/// (planner/closed_loop_budget.hpp) unless max_iterations or time_budget_s say otherwise.
void apply_configuration(const Configuration& c, stack::RunConfig& config, Mode mode = Mode::plan);

}  // namespace parkstack::runner
