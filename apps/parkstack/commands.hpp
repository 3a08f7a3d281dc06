#pragma once
// Each subcommand registers its options on the CLI11 app and returns the
// action to run once parsing succeeded; the action returns the exit code.
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "parkstack/planner/plan.hpp"

namespace parkstack::app {

using Action = std::function<int()>;

Action add_validate(CLI::App& app);
Action add_info(CLI::App& app);
Action add_generate(CLI::App& app);
Action add_plan(CLI::App& app);
Action add_bench(CLI::App& app);
Action add_run(CLI::App& app);
Action add_render(CLI::App& app);
Action add_check(CLI::App& app);
Action add_params(CLI::App& app);

/// One line on a plan: its cost, cusps and time, or why there is none.
std::string plan_summary(const planner::PlanResult& result, const planner::PlannerOptions& options);

}  // namespace parkstack::app
