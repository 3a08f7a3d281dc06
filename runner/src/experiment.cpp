#include "parkstack/runner/experiment.hpp"

#include <glob.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "parkstack/core/error.hpp"
#include "parkstack/planner/planner_settings.hpp"
#include "parkstack/scenarios/generate.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/parameters.hpp"

namespace parkstack::runner {

using nlohmann::json;

namespace {


bool has_glob(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

std::vector<std::string> expand_glob(const std::string& pattern) {
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  std::sort(out.begin(), out.end());
  return out;
}

ScenarioSource from_file(const std::string& file) {
  return {std::filesystem::path(file).stem().string(), file, ""};
}

// The sections of a configuration object (all but its name) into `conf`, each
// setting checked now rather than at the first run.
void read_sections(const json& c, Configuration& conf, const std::string& at) {
  auto fail = [&](const std::string& pointer, const std::string& problem) -> void {
    throw core::InputError(conf.where, pointer, problem);
  };
  conf.pointer = at;
  for (const auto& [section, values] : c.items()) {
    if (section == "name") continue;
    const bool is_planner = section == "planner";
    const bool is_setting = std::find(scenarios::kSettingsSections.begin(), scenarios::kSettingsSections.end(), section) !=
                            scenarios::kSettingsSections.end();
    if (!is_planner && !is_setting)
      fail(at + "/" + section, "unknown key (allowed here: name, planner, controller, imperfections, simulation, tracking)");
    if (!values.is_object()) fail(at + "/" + section, "must be an object");
    for (const auto& [key, v] : values.items()) {
      const std::string pointer = at + "/" + section + "/" + key;
      planner::SettingValue value;
      if (v.is_boolean()) value = v.get<bool>();
      else if (v.is_null() && is_planner) value = std::monostate{};
      else if (v.is_number() && std::isfinite(v.get<double>())) value = v.get<double>();
      else if (v.is_string() && is_planner) value = v.get<std::string>();
      else fail(pointer, is_planner ? "must be a number, a boolean, a name or null" : "must be a number or a boolean");
      if (is_planner) {
        conf.planner.push_back({key, value});
      } else if (std::holds_alternative<bool>(value)) {
        conf.settings.push_back({section, key, std::get<bool>(value)});
      } else {
        conf.settings.push_back({section, key, std::get<double>(value)});
      }
    }
  }
  stack::RunConfig probe;
  apply_configuration(conf, probe);
}

}  // namespace

Configuration parse_configuration(const std::string& json_text, const std::string& where) {
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::exception& e) {
    throw core::invalid_json(where, e.what());
  }
  if (!j.is_object()) throw core::InputError(where, "", "must be an object");
  Configuration conf;
  conf.where = where;
  if (j.contains("name")) {
    if (!j["name"].is_string()) throw core::InputError(where, "/name", "must be a string");
    conf.name = j["name"].get<std::string>();
  }
  read_sections(j, conf, "");
  return conf;
}

const char* to_string(Mode m) { return m == Mode::plan ? "plan" : "run"; }

std::vector<std::string> generator_names() {
  std::vector<std::string> out;
  for (const scenarios::Generator& g : scenarios::generators()) out.emplace_back(g.name);
  return out;
}

std::vector<ScenarioSource> scenario_sources(const std::vector<std::string>& args, const std::filesystem::path& base,
                                             const std::string& where) {
  std::vector<ScenarioSource> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (scenarios::find_generator(a)) {
      out.push_back({a, "", a});
      continue;
    }
    const std::string path = (std::filesystem::path(a).is_absolute() ? std::filesystem::path(a) : base / a).lexically_normal().string();
    if (!has_glob(a)) {
      out.push_back(from_file(path));
      continue;
    }
    const auto files = expand_glob(path);
    if (files.empty()) throw core::InputError(where, "/scenarios/" + std::to_string(i), "the pattern '" + a + "' matches no file");
    for (const auto& f : files) out.push_back(from_file(f));
  }
  return out;
}

Experiment load_experiment(const std::filesystem::path& file) {
  return parse_experiment(scenarios::read_text_file(file), file);
}

Experiment parse_experiment(const std::string& text, const std::filesystem::path& file) {
  const std::string where = file.string();
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw core::invalid_json(where, e.what());
  }
  auto fail = [&](const std::string& pointer, const std::string& problem) -> void {
    throw core::InputError(where, pointer, problem);
  };
  if (!j.is_object()) fail("", "must be an object");
  static const std::vector<std::string> keys = {"name", "description", "mode", "runs", "first_seed", "scenarios", "configurations"};
  for (const auto& [key, unused] : j.items())
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      fail("/" + key, "unknown key (allowed here: name, description, mode, runs, first_seed, scenarios, configurations)");

  Experiment e;
  e.name = file.stem().string();
  if (j.contains("name")) {
    if (!j["name"].is_string()) fail("/name", "must be a string");
    e.name = j["name"].get<std::string>();
  }
  if (j.contains("mode")) {
    const json& m = j["mode"];
    if (!m.is_string() || (m != "plan" && m != "run")) fail("/mode", "must be \"plan\" or \"run\"");
    e.mode = m == "plan" ? Mode::plan : Mode::run;
  }
  if (j.contains("runs")) {
    if (!j["runs"].is_number_unsigned() || j["runs"].get<std::uint64_t>() < 1 || j["runs"].get<std::uint64_t>() > 10'000'000)
      fail("/runs", "must be a whole number from 1 to 10000000");
    e.runs = j["runs"].get<int>();
  }
  if (j.contains("first_seed")) {
    if (!j["first_seed"].is_number_unsigned()) fail("/first_seed", "must be a non-negative whole number");
    e.first_seed = j["first_seed"].get<std::uint64_t>();
  }

  if (!j.contains("scenarios")) fail("/scenarios", "is required but missing");
  const json& sc = j["scenarios"];
  if (!sc.is_array() || sc.empty()) fail("/scenarios", "must be a non-empty array of files, globs or generators");
  std::vector<std::string> args;
  for (std::size_t i = 0; i < sc.size(); ++i) {
    if (sc[i].is_string()) args.push_back(sc[i].get<std::string>());
    else if (sc[i].is_object() && sc[i].size() == 1 && sc[i].contains("generator") && sc[i]["generator"].is_string()) {
      const std::string g = sc[i]["generator"].get<std::string>();
      if (!scenarios::find_generator(g))
        fail("/scenarios/" + std::to_string(i) + "/generator",
             "unknown generator '" + g + "' (known: " + scenarios::generator_names_text() + ")");
      args.push_back(g);
    } else {
      fail("/scenarios/" + std::to_string(i), "must be a file, a glob, or {\"generator\": NAME}");
    }
  }
  e.scenarios = scenario_sources(args, file.parent_path(), where);
  for (std::size_t i = 0; i < e.scenarios.size(); ++i)
    if (!e.scenarios[i].file.empty()) (void)scenarios::load(e.scenarios[i].file);  // a bad scenario fails before any run

  if (!j.contains("configurations")) fail("/configurations", "is required but missing");
  const json& cs = j["configurations"];
  if (!cs.is_array() || cs.empty()) fail("/configurations", "must be a non-empty array");
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const std::string at = "/configurations/" + std::to_string(i);
    const json& c = cs[i];
    if (!c.is_object()) fail(at, "must be an object");
    Configuration conf;
    conf.where = where;
    if (!c.contains("name") || !c["name"].is_string() || c["name"].get<std::string>().empty())
      fail(at + "/name", "is required: a non-empty string that names the configuration in every output");
    conf.name = c["name"].get<std::string>();
    for (const auto& other : e.configurations)
      if (other.name == conf.name) fail(at + "/name", "'" + conf.name + "' names another configuration too");
    read_sections(c, conf, at);
    e.configurations.push_back(std::move(conf));
  }
  return e;
}

void apply_configuration(const Configuration& c, stack::RunConfig& config, Mode mode) {
  for (const auto& s : c.settings) {
    const std::string pointer = c.pointer + s.pointer();
    const stack::Parameter* p = stack::find_parameter(s.section, s.key);
    if (!p) throw core::InputError(c.where, pointer, "unknown key (`parkstack params` lists them)");
    stack::set_parameter(*p, config, s.value, c.where, pointer);
  }
  stack::check_consistency(config, c.where + " " + c.pointer);

  // The planner's section: one rule for every surface (planner::apply_settings).
  planner::SettingsRequest request;
  request.given = c.planner;
  request.default_mode = mode == Mode::run ? planner::DefaultMode::quality : planner::DefaultMode::paper;
  request.closed_loop = mode == Mode::run;
  if (const planner::SettingProblem p = planner::apply_settings(config.planner, request, "planner"))
    throw core::InputError(c.where, c.pointer + "/planner/" + p.key, p.problem);
}

}  // namespace parkstack::runner
