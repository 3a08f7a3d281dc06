#pragma once
// plan.json (DESIGN.md): written by `plan` and `run`, read by `render`.
// Coordinates are the scenario file's own (a recentring is undone).
#include <string>

#include "parkstack/core/scenario.hpp"
#include "parkstack/core/trace.hpp"
#include "parkstack/planner/plan.hpp"

namespace parkstack::app {

std::string plan_to_json(const planner::PlanResult& result, const planner::PlannerOptions& options,
                         const core::Scenario& scenario);
void write_text(const std::string& file, const std::string& text);
/// One line: status, cost, time to the first path, iterations.
std::string plan_summary(const planner::PlanResult& result);

/// What `render` needs back from plan.json, in the scenario's own (recentred) coordinates.
struct PlanFile {
  core::Path path, path_before_opt;
  std::vector<std::vector<core::Pose>> tree;
};
PlanFile read_plan_json(const std::string& file, const core::Scenario& scenario);

/// trace.csv back into a trace, in the scenario's own (recentred) coordinates.
core::Trace read_trace_csv(const std::string& file, const core::Scenario& scenario);

}  // namespace parkstack::app
