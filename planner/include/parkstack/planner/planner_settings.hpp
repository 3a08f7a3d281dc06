#pragma once
// Every planner setting as one row of one table: its key (experiment files,
// plan.json's config, Python's keyword arguments), command-line flag, unit,
// range, doc, the member it sets and the planners that take it; its default is
// PlannerOptions{}'s. The CLI flags and their help, the experiment keys and
// their checks, the matrix's reproduce flags, plan.json's config, the planner
// section of runner/experiment.schema.json and Python's keywords and docstring
// are all made from it, as stack/parameters.hpp's table makes the closed
// loop's. A new option is one row (planner_settings.cpp) and one member
// (options.hpp): docs/architecture.md, "Add a planner option".
//
// Not rows: the seed (the run's, RunConfig::seed), record_tree (an output the
// command asks for) and the quality preset (quality_mode.hpp: a preset of rows).
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "parkstack/planner/options.hpp"
#include "parkstack/planner/quality_mode.hpp"

namespace parkstack::planner {

/// A value as a surface gives it: none (a count not set), a number, true or false, or a name.
using SettingValue = std::variant<std::monostate, double, bool, std::string>;

enum class SettingType {
  number,  // a finite number in the range
  whole,   // a whole number in the range
  count,   // a whole number in the range, or none (max_iterations: the clock alone)
  toggle,  // true or false: on the command line --flag and --no-flag
  name,    // one of the row's names
};

/// Where --help and the docs list a setting.
enum class SettingGroup { base, quality, arrt, hybrid };

/// A set of planners, one bit per PlannerKind.
using PlannerSet = unsigned;
constexpr PlannerSet planner_bit(PlannerKind k) { return 1u << static_cast<unsigned>(k); }

struct PlannerSetting {
  std::string key{};   // experiment and plan.json key, Python keyword
  std::string flag{};  // command-line flag
  std::string unit{};  // "m", "s", "rad", or "" for none
  std::string doc{};   // one sentence; the planners it applies to are applies_text()'s
  SettingGroup group = SettingGroup::base;
  SettingType type = SettingType::number;
  PlannerSet planners = 0;  // the planners that take it: given with another, it is an error
  double min = 0.0;         // number, whole, count: the inclusive range
  double max = 0.0;
  bool above_min = false;   // min itself excluded (a time budget of 0 plans nothing)
  std::vector<std::string> names{};  // SettingType::name
  // The error when given with a planner that does not take it; "": "applies to planner X only".
  std::string not_taken_because{};
  bool flag_takes_word = false;  // a toggle written `--flag true|false` on the command line (Hybrid A*'s)
  std::function<SettingValue(const PlannerOptions&)> get{};
  std::function<void(PlannerOptions&, const SettingValue&)> put{};  // a value value_problem() took
};

/// The table, in the order of plan.json's config.
std::span<const PlannerSetting> planner_settings();
/// The row with this key; nullptr when there is none.
const PlannerSetting* find_planner_setting(std::string_view key);

/// What is wrong with a value for the row, "" when it is taken.
std::string value_problem(const PlannerSetting& row, const SettingValue& value);
/// A command line's text as the row's value (a toggle's "true" or "false"); none when it is not one.
std::optional<SettingValue> value_of_text(const PlannerSetting& row, const std::string& text);
/// A value as it is typed again: "0.5", "true", "arrt", "none" (numbers in the shortest exact form).
std::string value_text(const SettingValue& value);
/// The range a value must be in, for help and errors: "[0, 1]", "> 0", ">= 0.001", "arrt | portfolio".
std::string range_text(const PlannerSetting& row);
/// The planners that take it: "every planner", "arrt, portfolio".
std::string applies_text(const PlannerSetting& row);
bool applies_to(const PlannerSetting& row, PlannerKind planner);
bool applies_to_every_planner(const PlannerSetting& row);

/// The planner object of experiment.schema.json's configurations (its properties and
/// additionalProperties), as JSON text; the schema file holds exactly this.
std::string planner_schema_json();

/// A setting as a surface gives it: an experiment key, a flag, a Python keyword.
struct GivenSetting {
  std::string key;  // a row's key, or "quality" for the preset
  SettingValue value;
};

/// What a plan's options are made of. One rule for every surface (CLI, experiment
/// files, Python): the preset first (said, or the default mode's for the planner in
/// force), then each setting given in order (the later wins), then the closed loop's
/// budget under the max_iterations and time_budget_s given.
struct SettingsRequest {
  std::vector<GivenSetting> given;
  DefaultMode default_mode = DefaultMode::paper;  // the mode where "quality" is not given
  bool closed_loop = false;                       // apply_closed_loop_budget (closed_loop_budget.hpp)
};

/// The first problem with a request: the key it names ("quality" for the preset) and why.
struct SettingProblem {
  std::string key;
  std::string problem;
  explicit operator bool() const { return !problem.empty(); }
};

/// Applies the request over o; on a problem o is left part-way. `planner_word` is how the
/// surface names the planner setting in an error ("planner", "--planner").
SettingProblem apply_settings(PlannerOptions& o, const SettingsRequest& request, std::string_view planner_word);

/// The error for a key that is not a row's nor "quality": the nearest key, and where the keys are listed.
std::string unknown_key_text(const std::string& key);

}  // namespace parkstack::planner

namespace parkstack::planner::testing {

/// Adds a row to the table while it lives (a test shows that every surface picks a
/// new row up with no other edit); rows added last are removed first.
class ExtraPlannerSetting {
 public:
  explicit ExtraPlannerSetting(PlannerSetting row);
  ~ExtraPlannerSetting();
  ExtraPlannerSetting(const ExtraPlannerSetting&) = delete;
  ExtraPlannerSetting& operator=(const ExtraPlannerSetting&) = delete;
};

}  // namespace parkstack::planner::testing
