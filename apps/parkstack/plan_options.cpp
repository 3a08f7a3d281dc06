#include "plan_options.hpp"

#include "flag_checks.hpp"
#include "parkstack/core/error.hpp"

namespace parkstack::app {

void add_plan_flags(CLI::App& app, PlanFlags& f, bool with_seed) {
  if (with_seed) app.add_option("--seed", f.seed, "Seed of every random choice (default: the scenario's, else 1)");
  app.add_option("--time-budget", f.time_budget_s, "Planning time budget (s)")->check(number_check(0.0));
  app.add_option("--iterations", f.iterations, "Planning iteration budget (deterministic)")->check(count_check());
  app.add_option("--planner", f.planner, "Planner")->check(name_check(planner::planner_names()));
  app.add_option("--opt", f.opt, "Path optimisation (every planner)")->check(name_check(planner::opt_names()));
  app.add_flag("--anytime", f.anytime, "Keep improving until the budget ends (default: stop at the first path)");
  f.arrt_only = {
      app.add_option("--nn", f.nn, "Nearest neighbour (arrt only)")->check(name_check(planner::nn_names())),
      app.add_option("--node-spacing", f.node_spacing_m, "Arc length between the new nodes of one Steer (m, arrt only)")
          ->check(number_check(1e-3)),
      app.add_option("--near-radius", f.near_radius_max_m, "Cap of the RRT* near radius (m, arrt only)")
          ->check(number_check(1e-3)),
  };
}

void apply_plan_flags(const PlanFlags& f, stack::RunConfig& config) {
  planner::PlannerOptions& o = config.planner;
  if (f.seed) config.seed = *f.seed;
  o.time_budget_s = f.time_budget_s;
  o.max_iterations = f.iterations;
  o.planner = *planner::parse_planner(f.planner);  // the validators accept known names only
  o.opt = *planner::parse_opt(f.opt);
  o.anytime = f.anytime;
  if (o.planner != planner::PlannerKind::arrt)
    for (const CLI::Option* option : f.arrt_only)
      if (option->count() > 0)
        throw core::InputError("command line", option->get_name(), "applies to --planner arrt only, not " + f.planner);
  o.arrt.nn = *planner::parse_nn(f.nn);
  o.arrt.node_spacing_m = f.node_spacing_m;
  o.arrt.near_radius_max_m = f.near_radius_max_m;
}

}  // namespace parkstack::app
