#pragma once
// The pipeline, as one call: plan, check, execute in closed loop, judge.
// The CLI, the tests, the benchmarks (and later bindings) all go through it.
#include <optional>
#include <string>
#include <vector>

#include "parkstack/core/path.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/plan.hpp"
#include "parkstack/sim/closed_loop.hpp"
#include "parkstack/stack/plan_check.hpp"
#include "parkstack/stack/run_config.hpp"

namespace parkstack::stack {

struct RunResult {
  std::optional<planner::PlanResult> plan;   // set by run(); execute() is given a path instead
  PlanCheck check;                           // of the path against the real car; absent without a path
  std::optional<sim::RunResult> execution;   // the closed loop; absent when nothing was driven
  bool pass = false;                         // a path, that passes its check and drives to a passing verdict
  std::vector<std::string> reasons;          // why not: "no path: ...", "plan check: ...", then the drive's
  double wall_time_s = 0.0;
  // The extra margin the driven plan was planned with: the run's, or where space was
  // short the short-space one (run_config.hpp's TrackingMargins). Set by run().
  std::optional<double> plan_margin_m;
  bool driven() const { return execution.has_value(); }
};

struct ExecuteOptions {
  bool strict = false;  // a path that fails its check is not driven
};

/// Plans for the car made harder by config.tracking (planning_scenario), then
/// executes the path on the real car. With no path, the result holds the
/// planner's result and the reason, and nothing is driven.
RunResult run(const core::Scenario& scenario, const RunConfig& config);

/// Executes a given path (in the scenario's recentred coordinates): checks it,
/// then drives it, unless strict and the check failed.
RunResult execute(const core::Scenario& scenario, const core::Path& path, const RunConfig& config,
                  const ExecuteOptions& options = {});

}  // namespace parkstack::stack
