#include "parkstack/stack/run.hpp"

#include <chrono>

namespace parkstack::stack {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The drive, judged: the check's reasons first, then the closed loop's.
void drive(const core::Scenario& s, const core::Path& path, const RunConfig& config, const ExecuteOptions& options,
           RunResult& out) {
  out.check = check_plan(s, path);
  for (const auto& r : out.check.reasons) out.reasons.push_back("plan check: " + r);
  if (options.strict && !out.check.pass) {
    out.reasons.push_back("not driven: the plan failed its check (--strict)");
    return;
  }
  out.execution = sim::run_closed_loop(s, path, config.controller, sim_params(config));
  const auto& verdict = out.execution->verdict;
  out.reasons.insert(out.reasons.end(), verdict.reasons.begin(), verdict.reasons.end());
  out.pass = out.check.pass && verdict.pass;
}

}  // namespace

RunResult run(const core::Scenario& scenario, const RunConfig& config) {
  const auto start = Clock::now();
  RunResult out;
  const planner::PlannerOptions options = planner_options(config);
  out.plan = planner::plan(planning_scenario(scenario, config.tracking), options);
  if (out.plan->status == planner::PlanStatus::found) {
    drive(scenario, out.plan->path, config, {}, out);
  } else {
    out.reasons.push_back("no path: " + planner::failure_reason(*out.plan, options));
  }
  out.wall_time_s = seconds_since(start);
  return out;
}

RunResult execute(const core::Scenario& scenario, const core::Path& path, const RunConfig& config,
                  const ExecuteOptions& options) {
  const auto start = Clock::now();
  RunResult out;
  drive(scenario, path, config, options, out);
  out.wall_time_s = seconds_since(start);
  return out;
}

}  // namespace parkstack::stack
