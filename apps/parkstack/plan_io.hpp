#pragma once
// plan.json (DESIGN.md): written by `plan` and `run`, read by `render`.
// Coordinates are the scenario file's own (a recentring is undone).
#include <string>

#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/plan.hpp"

namespace parkstack::app {

std::string plan_to_json(const planner::PlanResult& result, const planner::PlannerOptions& options,
                         const core::Scenario& scenario);
void write_text(const std::string& file, const std::string& text);
/// One line: status, cost, time to the first path, iterations.
std::string plan_summary(const planner::PlanResult& result);

}  // namespace parkstack::app
