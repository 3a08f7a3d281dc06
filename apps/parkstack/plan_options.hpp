#pragma once
// The planner options shared by `plan` and `run`.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/plan.hpp"

namespace parkstack::app {

struct PlanFlags {
  std::optional<std::uint64_t> seed;
  double time_budget_s = 10.0;
  std::optional<std::int64_t> iterations;
  std::string planner = "arrt";
  std::string nn = "euclidean";
  std::string opt = "dijkstra";
  bool anytime = false;
  double node_spacing_m = planner::PlannerOptions{}.node_spacing_m;
  double near_radius_max_m = planner::PlannerOptions{}.near_radius_max_m;
};

void add_plan_flags(CLI::App& app, PlanFlags& flags);
/// The options for this scenario: --seed, else the scenario's seed, else 1.
planner::PlannerOptions to_options(const PlanFlags& flags, const core::Scenario& scenario);

}  // namespace parkstack::app
