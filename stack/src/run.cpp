#include "parkstack/stack/run.hpp"

#include <algorithm>
#include <chrono>

namespace parkstack::stack {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Replanning from where the car stands, with the run's planner: for the car
// made harder by the tracking margins when the pose allows, else with less of
// the extra margin, down to none (near an obstacle the margin may not fit). The goal is asked for
// tighter than the run's tolerance so the replan is worth its manoeuvre.
sim::Replanner replanner(const core::Scenario& scenario, const RunConfig& config) {
  return [scenario, config, attempt = std::uint64_t{0}](const core::Pose& from,
                                                        const core::Obstacles& seen) mutable -> sim::ReplanOutcome {
    planner::PlannerOptions options = planner_options(config);
    options.seed = config.seed + 7919 * ++attempt;  // seeded, and a fresh tree each time
    options.record_tree = false;
    options.anytime = false;
    options.goal_dist_m = std::min(options.goal_dist_m, 0.3 * scenario.goal_tolerance.position_m);
    options.goal_angle_rad = std::min(options.goal_angle_rad, 0.3 * scenario.goal_tolerance.heading_rad);
    planner::PlanResult r;
    for (const double share : {1.0, 0.5, 0.0}) {  // of the extra margin: less where the pose needs it
      TrackingMargins margins = config.tracking;
      margins.extra_margin_m *= share;
      core::Scenario request = planning_scenario(scenario, margins);
      request.init = from;
      // What the sensors saw (an agent standing in the way) is planned around as the map is.
      auto& o = request.obstacles;
      o.circles.insert(o.circles.end(), seen.circles.begin(), seen.circles.end());
      r = planner::plan(request, options);
      if (r.status != planner::PlanStatus::invalid_start) break;
    }
    if (r.status != planner::PlanStatus::found) return {{}, planner::failure_reason(r, options)};
    return {std::move(r.path), ""};
  };
}

// The drive, judged: the check's reasons first, then the closed loop's.
void drive(const core::Scenario& s, const core::Path& path, const RunConfig& config, const ExecuteOptions& options,
           RunResult& out) {
  out.check = check_plan(s, path);
  for (const auto& r : out.check.reasons) out.reasons.push_back("plan check: " + r);
  if (options.strict && !out.check.pass) {
    out.reasons.push_back("not driven: the plan failed its check (--strict)");
    return;
  }
  out.execution = sim::run_closed_loop(s, path, config.controller, sim_params(config), config.replanning,
                                       replanner(s, config));
  const auto& verdict = out.execution->verdict;
  out.reasons.insert(out.reasons.end(), verdict.reasons.begin(), verdict.reasons.end());
  out.pass = out.check.pass && verdict.pass;
}

// The plan at the run's margins, or where space is short (no path, or more changes of
// gear than short_space_gear_changes) the cheaper of it and the plan at the short-space
// margin and cusp penalty, both weighed at that penalty; `driven` gets the margins and
// penalty of the plan kept, for its replans.
planner::PlanResult plan_for_the_space(const core::Scenario& scenario, const RunConfig& config, RunConfig& driven) {
  const planner::PlannerOptions options = planner_options(config);
  planner::PlanResult roomy = planner::plan(planning_scenario(scenario, config.tracking), options);
  const bool found = roomy.status == planner::PlanStatus::found;
  const TrackingMargins& t = config.tracking;
  if ((found && roomy.cusps <= t.short_space_gear_changes) || t.short_space_margin_m >= t.extra_margin_m) return roomy;
  TrackingMargins short_space = t;
  short_space.extra_margin_m = t.short_space_margin_m;
  planner::PlannerOptions short_options = options;
  if (options.cusp_penalty_m > 0.0)
    short_options.cusp_penalty_m = std::max(options.cusp_penalty_m, t.short_space_cusp_penalty_m);
  planner::PlanResult tight = planner::plan(planning_scenario(scenario, short_space), short_options);
  const planner::ManoeuvreCost cost = short_options.manoeuvre_cost_with_long_reverse();
  const auto tight_cost = planner::manoeuvre_cost_m(tight, cost);
  if (!tight_cost || (found && *planner::manoeuvre_cost_m(roomy, cost) <= *tight_cost)) return roomy;
  driven.tracking = short_space;
  driven.planner.cusp_penalty_m = short_options.cusp_penalty_m;
  tight.stats.elapsed_s += roomy.stats.elapsed_s;  // both plans' time is the plan's
  return tight;
}

}  // namespace

RunResult run(const core::Scenario& scenario, const RunConfig& config) {
  const auto start = Clock::now();
  RunResult out;
  RunConfig driven = config;
  out.plan = plan_for_the_space(scenario, config, driven);
  out.plan_margin_m = driven.tracking.extra_margin_m;
  if (out.plan->status == planner::PlanStatus::found) {
    drive(scenario, out.plan->path, driven, {}, out);
  } else {
    out.reasons.push_back("no path: " + planner::failure_reason(*out.plan, planner_options(config)));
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
