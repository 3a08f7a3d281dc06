#include "plan_options.hpp"

namespace parkstack::app {

void add_plan_flags(CLI::App& app, PlanFlags& f) {
  app.add_option("--seed", f.seed, "Seed of every random choice (default: the scenario's, else 1)");
  app.add_option("--time-budget", f.time_budget_s, "Planning time budget in seconds")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--iterations", f.iterations, "Planning iteration budget (deterministic)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--planner", f.planner, "Planner")
      ->check(CLI::IsMember({"arrt", "ompl-rrtconnect", "ompl-rrtstar", "ompl-informed-rrtstar", "ompl-bitstar"}));
  app.add_option("--nn", f.nn, "Nearest neighbour (arrt)")
      ->check(CLI::IsMember({"euclidean", "reeds_shepp", "reeds_shepp_same_heading"}));
  app.add_option("--opt", f.opt, "Path optimisation")->check(CLI::IsMember({"dijkstra", "smart", "none"}));
  app.add_option("--node-spacing", f.node_spacing_m, "Arc length between the new nodes of one Steer (m)")
      ->check(CLI::PositiveNumber);
  app.add_option("--near-radius", f.near_radius_max_m, "Cap of the RRT* near radius (m)")->check(CLI::PositiveNumber);
  app.add_flag("--anytime", f.anytime, "Keep improving until the budget ends (default: stop at the first path)");
}

planner::PlannerOptions to_options(const PlanFlags& f, const core::Scenario& s) {
  planner::PlannerOptions o;
  o.seed = f.seed ? *f.seed : s.seed.value_or(1);
  o.time_budget_s = f.time_budget_s;
  o.max_iterations = f.iterations;
  o.planner = *planner::parse_planner(f.planner);  // the CLI validators accept only known names
  o.nn = *planner::parse_nn(f.nn);
  o.opt = *planner::parse_opt(f.opt);
  o.anytime = f.anytime;
  o.node_spacing_m = f.node_spacing_m;
  o.near_radius_max_m = f.near_radius_max_m;
  return o;
}

}  // namespace parkstack::app
