// The planner settings table is the source of every surface: a command line's
// flags, an experiment's keys, the matrix's reproduce flags, plan.json's config
// and the experiment schema. A row added here (as a contributor adds one, with
// no other edit) shows up on each; every real row goes through each the same way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "parkstack/core/error.hpp"
#include "parkstack/planner/planner_settings.hpp"
#include "parkstack/runner/experiment.hpp"
#include "parkstack/runner/matrix.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/files.hpp"
#include "plan_options.hpp"
#include "test_support.hpp"

namespace parkstack {
namespace {

using nlohmann::json;

const std::string kScenario = (test::kScenarioRoot / "paper/parallel_no_obstacle.json").string();

// The options `plan` would use with these flags.
planner::PlannerOptions from_command_line(std::vector<std::string> args) {
  CLI::App app;
  app::PlanFlags flags;
  app::add_plan_flags(app, flags, /*with_seed=*/true, app::PlanCommand::plan);
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  app.parse(args);
  stack::RunConfig config;
  app::apply_plan_flags(flags, config);
  return config.planner;
}

// The options an experiment configuration with this planner section gives.
planner::PlannerOptions from_experiment(const json& planner_section) {
  const runner::Configuration c = runner::parse_configuration(json{{"planner", planner_section}}.dump(), "test.json");
  stack::RunConfig config;
  runner::apply_configuration(c, config);
  return config.planner;
}

// The reproduce command of the first run of a one-configuration experiment.
std::string reproduce_flags(const json& planner_section) {
  runner::Experiment e;
  e.runs = 1;
  e.scenarios = runner::scenario_sources({kScenario}, "", "test");
  e.configurations = {runner::parse_configuration(json{{"name", "a"}, {"planner", planner_section}}.dump(), "test.json")};
  const runner::Matrix m(e);
  return m.reproduce_command(m.runs().front());
}

json config_of(const planner::PlannerOptions& o) {
  stack::RunConfig config;
  config.planner = o;
  return json::parse(stack::config_json_text(config, scenarios::load(kScenario)))["planner"];
}

std::string error_of(auto&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

// A new Accelerated RRT* option, as a contributor would add it: one row (its member
// here an existing one, node_spacing_m, since a test cannot add a member).
planner::PlannerSetting dummy_row() {
  planner::PlannerSetting r;
  r.key = "dummy_spacing_m";
  r.flag = "--dummy-spacing";
  r.unit = "m";
  r.doc = "A row added by a test";
  r.group = planner::SettingGroup::arrt;
  r.type = planner::SettingType::number;
  r.planners = planner::planner_bit(planner::PlannerKind::arrt) | planner::planner_bit(planner::PlannerKind::portfolio);
  r.min = 0.001;
  r.max = 5.0;
  r.get = [](const planner::PlannerOptions& o) { return planner::SettingValue(o.arrt.node_spacing_m); };
  r.put = [](planner::PlannerOptions& o, const planner::SettingValue& v) { o.arrt.node_spacing_m = std::get<double>(v); };
  return r;
}

TEST(PlannerSettings, ANewRowIsOnEverySurfaceWithNoOtherEdit) {
  const planner::testing::ExtraPlannerSetting extra(dummy_row());
  // The command line: a flag, its help, its range and its planners.
  EXPECT_EQ(from_command_line({"--dummy-spacing", "0.7"}).arrt.node_spacing_m, 0.7);
  EXPECT_EQ(error_of([] { from_command_line({"--dummy-spacing", "9"}); }),
            "command line: --dummy-spacing: must be in [0.001, 5]");
  EXPECT_EQ(error_of([] { from_command_line({"--planner", "hybrid-astar", "--dummy-spacing", "0.7"}); }),
            "command line: --dummy-spacing: applies to --planner arrt or portfolio only, not hybrid-astar");
  CLI::App app;
  app::PlanFlags flags;
  app::add_plan_flags(app, flags, true, app::PlanCommand::run);
  EXPECT_NE(app.help().find("--dummy-spacing NUMBER"), std::string::npos);
  EXPECT_NE(app.help().find("A row added by a test, [0.001, 5] (arrt, portfolio) [m; default 1]"), std::string::npos);
  // An experiment's key and its checks.
  EXPECT_EQ(from_experiment({{"dummy_spacing_m", 0.7}}).arrt.node_spacing_m, 0.7);
  EXPECT_EQ(error_of([] { from_experiment({{"dummy_spacing_m", 9}}); }), "test.json: /planner/dummy_spacing_m: must be in [0.001, 5]");
  EXPECT_EQ(error_of([] { from_experiment({{"dummy_spacing_m", "far"}}); }), "test.json: /planner/dummy_spacing_m: must be a number");
  EXPECT_EQ(error_of([] { from_experiment({{"dummy_spacing", 1}}); }),
            "test.json: /planner/dummy_spacing: unknown key (did you mean 'dummy_spacing_m'? `parkstack params --planner` lists them)");
  // The matrix's reproduce command, plan.json's config and the schema.
  EXPECT_NE(reproduce_flags({{"dummy_spacing_m", 0.7}}).find(" --dummy-spacing 0.7 "), std::string::npos);
  planner::PlannerOptions o;
  o.arrt.node_spacing_m = 0.7;
  EXPECT_EQ(config_of(o)["dummy_spacing_m"], 0.7);
  o.planner = planner::PlannerKind::hybrid_astar;
  EXPECT_FALSE(config_of(o).contains("dummy_spacing_m")) << "an arrt row is recorded only where the planner takes it";
  const json schema = json::parse(planner::planner_schema_json())["properties"]["dummy_spacing_m"];
  EXPECT_EQ(schema["type"], "number");
  EXPECT_EQ(schema["minimum"], 0.001);
  EXPECT_EQ(schema["maximum"], 5.0);
}

TEST(PlannerSettings, TheRowIsGoneWithTheTestsScope) {
  EXPECT_EQ(planner::find_planner_setting("dummy_spacing_m"), nullptr);
  EXPECT_NE(error_of([] { from_experiment({{"dummy_spacing_m", 0.7}}); }).find("unknown key"), std::string::npos);
}

// A value of the row other than its default, inside its range.
planner::SettingValue another_value(const planner::PlannerSetting& row) {
  const planner::SettingValue d = row.get(planner::PlannerOptions{});
  switch (row.type) {
    case planner::SettingType::toggle: return !std::get<bool>(d);
    case planner::SettingType::name: return row.names.back() == std::get<std::string>(d) ? row.names.front() : row.names.back();
    default: break;
  }
  double v = std::isinf(row.max) ? 2.0 * row.min + 1.0 : 0.5 * (row.min + row.max);
  if (row.type != planner::SettingType::number) v = std::floor(v);
  return v;
}

json as_json(const planner::SettingValue& v) {
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  return nullptr;
}

TEST(PlannerSettings, EveryRowSetsTheSameMemberFromEverySurface) {
  for (const planner::PlannerSetting& row : planner::planner_settings()) {
    SCOPED_TRACE(row.key);
    const planner::SettingValue value = another_value(row);
    // With a planner that takes it (the first in the table's order), unless it is the planner itself.
    std::string planner_name;
    for (const std::string& name : planner::planner_names())
      if (planner_name.empty() && planner::applies_to(row, *planner::parse_planner(name))) planner_name = name;
    json section = {{row.key, as_json(value)}};
    std::vector<std::string> args;
    if (row.key != "planner") {
      section["planner"] = planner_name;
      args = {"--planner", planner_name};
    }
    if (row.type == planner::SettingType::toggle && !row.flag_takes_word) {
      args.push_back(std::get<bool>(value) ? row.flag : "--no-" + row.flag.substr(2));
    } else {
      args.push_back(row.flag);
      args.push_back(planner::value_text(value));
    }
    const planner::PlannerOptions cli = from_command_line(args);
    const planner::PlannerOptions file = from_experiment(section);
    EXPECT_EQ(row.get(cli), value);
    EXPECT_EQ(row.get(file), value);
    EXPECT_EQ(config_of(file)[row.key], as_json(value));
    const std::string flags = reproduce_flags(section);
    const bool plain_toggle = row.type == planner::SettingType::toggle && !row.flag_takes_word;
    const std::string typed = plain_toggle ? args.back() : row.flag + " " + args.back();
    EXPECT_NE(flags.find(" " + typed + " "), std::string::npos) << flags;
  }
}

}  // namespace
}  // namespace parkstack
