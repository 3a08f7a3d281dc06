#include "parkstack/stack/run_config.hpp"

#include "parkstack/core/error.hpp"

namespace parkstack::stack {

core::Scenario planning_scenario(const core::Scenario& scenario, const TrackingMargins& margins) {
  core::Scenario planning = scenario;
  planning.car.min_turning_radius *= margins.radius_factor;
  planning.car.safety_margin += margins.extra_margin_m;
  return planning;
}

planner::PlannerOptions planner_options(const RunConfig& config) {
  planner::PlannerOptions o = config.planner;
  o.seed = config.seed;
  return o;
}

sim::SimParams sim_params(const RunConfig& config) {
  sim::SimParams p = config.sim;
  p.imperfections.seed = config.seed;
  return p;
}

void check_consistency(const RunConfig& config, const std::string& where) {
  if (config.controller.lookahead_min_m > config.controller.lookahead_max_m)
    throw core::InputError(where, "/controller/lookahead_min_m", "must not exceed lookahead_max_m (--lookahead-max)");
  const auto& u = config.sim.sensing.ultrasonic;
  if (u.min_range_m >= u.max_range_m)
    throw core::InputError(where, "/sensing/ultrasonic_min_range_m", "must be less than ultrasonic_max_range_m (--ultrasonic-range)");
}

}  // namespace parkstack::stack
