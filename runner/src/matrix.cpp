#include "parkstack/runner/matrix.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "parkstack/core/number_text.hpp"
#include "parkstack/planner/planner_settings.hpp"
#include "parkstack/scenarios/generate.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/files.hpp"
#include "parkstack/stack/parameters.hpp"
#include "parkstack/stack/provenance.hpp"

namespace parkstack::runner {

namespace {

core::Scenario generate(const std::string& generator, std::uint64_t seed) {
  return scenarios::find_generator(generator)->make(seed);  // the experiment's loader checked the name
}

// The configuration's settings as command-line flags, from the same tables.
std::string configuration_flags(const Configuration& c, Mode mode) {
  std::string out;
  for (const auto& s : c.planner) {
    if (s.key == "quality") {
      // The preset said: --quality, or --paper-mode where the command's default is the quality mode.
      const bool on = std::holds_alternative<bool>(s.value) && std::get<bool>(s.value);
      out += on ? " --quality" : mode == Mode::run ? " --paper-mode" : "";
      continue;
    }
    const planner::PlannerSetting* row = planner::find_planner_setting(s.key);
    if (!row) continue;  // apply_configuration refused the configuration already
    if (row->type == planner::SettingType::toggle && !row->flag_takes_word)
      out += std::get<bool>(s.value) ? " " + row->flag : " --no-" + row->flag.substr(2);
    else
      out += " " + row->flag + " " + planner::value_text(s.value);
  }
  if (mode == Mode::plan) return out;  // `plan` takes no closed-loop flags
  for (const auto& s : c.settings) {
    const stack::Parameter* p = stack::find_parameter(s.section, s.key);
    if (!p) continue;
    if (p->is_boolean()) out += std::get<bool>(s.value) ? " " + p->flag_name() : " --no-" + std::string(p->flag);
    else out += " " + p->flag_name() + " " + core::exact_text(std::get<double>(s.value));
  }
  return out;
}

}  // namespace

std::string PlannedRun::key() const { return scenario_sha256 + ":" + config_hash + ":" + std::to_string(seed); }

Matrix::Matrix(Experiment e, std::function<void(stack::RunConfig&)> overrides, std::string override_flags)
    : experiment_(std::move(e)), overrides_(std::move(overrides)), override_flags_(std::move(override_flags)) {
  for (const auto& src : experiment_.scenarios)
    file_setups_.push_back(src.file.empty() ? stack::Setup{} : stack::load_setup(src.file));
  std::size_t index = 0;
  for (std::size_t si = 0; si < experiment_.scenarios.size(); ++si) {
    const ScenarioSource& src = experiment_.scenarios[si];
    // A generated scenario is identified by its own text: each seed draws another.
    std::vector<std::string> sha_of_seed(static_cast<std::size_t>(experiment_.runs), src.file.empty() ? "" : stack::identify_file(src.file).sha256);
    if (src.file.empty())
      for (int k = 0; k < experiment_.runs; ++k)
        sha_of_seed[static_cast<std::size_t>(k)] = stack::sha256_hex(scenarios::to_json(scenario_for(si, experiment_.first_seed + static_cast<std::uint64_t>(k))));
    const core::Scenario first = scenario_for(si, experiment_.first_seed);
    for (std::size_t ci = 0; ci < experiment_.configurations.size(); ++ci) {
      // The configuration hash: the mode and every option in force but the seed.
      auto config = nlohmann::json::parse(stack::config_json_text(config_for(si, ci), first));
      config.erase("seed");
      const std::string config_hash = stack::sha256_hex(std::string(to_string(experiment_.mode)) + config.dump());
      for (int k = 0; k < experiment_.runs; ++k) {
        PlannedRun r;
        r.index = index++;
        r.scenario = si;
        r.configuration = ci;
        r.seed = experiment_.first_seed + static_cast<std::uint64_t>(k);
        r.scenario_sha256 = sha_of_seed[static_cast<std::size_t>(k)];
        r.config_hash = config_hash;
        runs_.push_back(std::move(r));
      }
    }
  }
}

core::Scenario Matrix::scenario_for(std::size_t scenario, std::uint64_t seed) const {
  const ScenarioSource& src = experiment_.scenarios[scenario];
  if (!src.file.empty()) return file_setups_[scenario].scenario;
  core::Scenario s = generate(src.generator, seed);
  s.name = src.name;
  return s;
}

stack::RunConfig Matrix::config_for(std::size_t scenario, std::size_t configuration) const {
  // Defaults < the scenario file's settings < the configuration's < the command line's.
  stack::RunConfig c = experiment_.scenarios[scenario].file.empty() ? stack::RunConfig{} : file_setups_[scenario].config;
  apply_configuration(experiment_.configurations[configuration], c, experiment_.mode);
  if (overrides_) overrides_(c);
  return c;
}

stack::Setup Matrix::setup(const PlannedRun& run) const {
  stack::Setup s;
  s.file = experiment_.scenarios[run.scenario].file;
  s.scenario = scenario_for(run.scenario, run.seed);
  s.config = config_for(run.scenario, run.configuration);
  s.config.seed = run.seed;
  return s;
}

std::optional<PlannedRun> Matrix::find(const std::string& key) const {
  for (const PlannedRun& r : runs_)
    if (r.key() == key) return r;
  return std::nullopt;
}

std::string Matrix::reproduce_command(const PlannedRun& run) const {
  const ScenarioSource& src = experiment_.scenarios[run.scenario];
  const std::string command = experiment_.mode == Mode::plan ? "plan" : "run";
  const Configuration& configuration = experiment_.configurations[run.configuration];
  // A plan-mode experiment plans in the paper's mode unless it says "quality", as `parkstack plan`
  // does; a run-mode one as `parkstack run` does, in the quality mode unless it says "quality": false.
  const std::string flags = configuration_flags(configuration, experiment_.mode) + override_flags_ + " --seed " + std::to_string(run.seed);
  if (!src.file.empty()) return "parkstack " + command + " " + src.file + flags;
  const std::string generated = src.name + "_" + std::to_string(run.seed) + ".json";
  return "parkstack generate " + src.generator + " --seed " + std::to_string(run.seed) + " -o " + generated +
         " && parkstack " + command + " " + generated + flags;
}

std::vector<PlannedRun> shard(const std::vector<PlannedRun>& runs, int k, int n) {
  std::vector<PlannedRun> out;
  for (const auto& r : runs)
    if (static_cast<int>(r.index % static_cast<std::size_t>(n)) == k - 1) out.push_back(r);
  return out;
}

}  // namespace parkstack::runner
