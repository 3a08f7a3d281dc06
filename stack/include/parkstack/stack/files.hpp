#pragma once
// The files of a run, read and written in one place (README "Outputs" and
// "Plans from other planners" document them):
//   plan.json    the planner's result, with provenance; read back as a plan to execute
//   plan .csv    x,y,heading[,direction]: a plan from any other program
//   trace.csv    kTraceHeader's 13 columns: one row per simulation step
//   agents.csv   kAgentsHeader's columns: one row per agent per step (a scenario with agents)
//   verdict.json the judgement of a run, with provenance
// All are in the scenario file's own coordinates: a recentring is undone on
// the way out and redone on the way in. Every number is written in its shortest
// round-trip form (core/number_text.hpp): read back, it is the same double, at
// any scale. The one exception is plan.json's "tree", drawn only, to the millimetre.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "parkstack/core/path.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/core/trace.hpp"
#include "parkstack/planner/plan.hpp"
#include "parkstack/stack/provenance.hpp"
#include "parkstack/stack/run.hpp"

namespace parkstack::stack {

/// trace.csv's columns, in order: the one list the writer, the reader and the
/// Python bindings use. Units: s, m, m, rad, m/s, rad, +1/-1, m, 0/1, rad, m, rad, count.
inline constexpr const char* kTraceHeader =
    "t,x,y,heading,speed,steer,gear,clearance,contact,steer_cmd,cross_track,heading_error,replans";
inline constexpr std::size_t kTraceColumnCount = 13;
using TraceValues = std::array<double, kTraceColumnCount>;

/// agents.csv's columns: time (s), the agent's name, its centre (m) and heading (rad),
/// 1 while present, its distance from the ego's footprint (m; empty when not present).
inline constexpr const char* kAgentsHeader = "t,agent,x,y,heading,present,distance";

/// A row as trace.csv's numbers, in the scenario file's own coordinates; and back.
TraceValues trace_values(const core::TraceRow& row, const core::Scenario& scenario);
core::TraceRow trace_row(const TraceValues& values, const core::Scenario& scenario);

std::string plan_json(const planner::PlanResult& result, const RunConfig& config, const core::Scenario& scenario,
                      const Provenance& provenance);
std::string trace_csv(const core::Trace& trace, const core::Scenario& scenario);
/// agents.csv of a closed-loop run ("" for a scenario without agents).
std::string agents_csv(const sim::RunResult& execution, const core::Scenario& scenario);
std::string verdict_json(const RunResult& result, const RunConfig& config, const core::Scenario& scenario,
                         const Provenance& provenance);

/// Every option in force as JSON text: the seed, the planner's options (the
/// Accelerated RRT*'s and Hybrid A*'s for the planners that take them), the goal tolerance and every closed-loop
/// setting. The `config` object of plan.json and verdict.json.
std::string config_json_text(const RunConfig& config, const core::Scenario& scenario);

/// A plan read back: the path to drive and, from plan.json, what else it drew.
struct PlanFile {
  core::Path path;
  core::Path path_before_opt;                     // plan.json only
  std::vector<std::vector<core::Pose>> tree;      // plan.json written with --tree
  std::optional<std::string> status;              // plan.json's status
};
/// plan.json (by the .json extension) or a CSV plan (.csv). Errors name the
/// file and the JSON pointer or line. Curvatures come from plan.json when it
/// has them, else from the headings (estimate_curvature); a CSV without the
/// direction column gets it from the motion against the heading. A plan.json
/// without a path (a failed plan) is an error unless `allow_no_path` (to draw its tree).
PlanFile read_plan(const std::filesystem::path& file, const core::Scenario& scenario, bool allow_no_path = false);
/// A plan given as poses in the scenario file's coordinates, read as a CSV plan
/// is: `directions` one +1 / -1 per pose, or empty for the motion against the
/// heading; curvatures estimated. Errors name `where` and the bad row
/// (`row_name` + its index counted from `first_row`).
core::Path path_from_poses(const std::vector<core::Pose>& poses, const std::vector<double>& directions,
                           const core::Scenario& scenario, const std::string& where, const std::string& row_name = "row ",
                           int first_row = 0);
core::Trace read_trace_csv(const std::filesystem::path& file, const core::Scenario& scenario);
/// The same readers on text already in memory (`where` names it in errors; a
/// plan is CSV when `where` ends in .csv, else plan.json).
PlanFile parse_plan(const std::string& text, const std::string& where, const core::Scenario& scenario,
                    bool allow_no_path = false);
core::Trace parse_trace_csv(const std::string& text, const std::string& where, const core::Scenario& scenario);

/// The fields of verdict.json a script reads most.
struct VerdictFile {
  bool pass = false;
  std::vector<std::string> reasons;
  std::optional<double> final_position_error_m, final_heading_error_rad, min_clearance_m;
  std::string scenario_sha256;
};
VerdictFile read_verdict_json(const std::filesystem::path& file);

/// Writes text to a file; core::InputError when it cannot.
void write_text(const std::filesystem::path& file, const std::string& text);
/// Creates the directory and its parents (none when they exist); returns it, or
/// throws core::InputError naming it and the system's reason.
std::filesystem::path make_dir(const std::filesystem::path& dir);

}  // namespace parkstack::stack
