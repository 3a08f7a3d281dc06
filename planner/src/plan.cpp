#include "parkstack/planner/plan.hpp"

#include <algorithm>
#include <cstdio>

#include "arrt.hpp"
#include "finish.hpp"
#include "hybrid_astar.hpp"
#include "hybrid_refine.hpp"
#include "ompl_baselines.hpp"
#include "portfolio.hpp"

namespace parkstack::planner {

PlanResult plan(const core::Scenario& scenario, const PlannerOptions& requested) {
  // The path must end within the scenario's own goal tolerance too.
  PlannerOptions options = requested;
  options.goal_dist_m = std::min(options.goal_dist_m, scenario.goal_tolerance.position_m);
  options.goal_angle_rad = std::min(options.goal_angle_rad, scenario.goal_tolerance.heading_rad);
  PlanResult result;
  {
    MotionChecker motion(scenario, options.sweep_step_m, options.rs);
    if (!motion.pose_free(scenario.init)) {
      result.status = PlanStatus::invalid_start;
      return result;
    }
    if (!motion.pose_free(scenario.goal)) {
      result.status = PlanStatus::invalid_goal;
      return result;
    }
    if (core::distance(scenario.init, scenario.goal) < options.goal_dist_m &&
        core::heading_difference(scenario.init.heading, scenario.goal.heading) < options.goal_angle_rad) {
      // Already there: the path is the single RS piece to the exact goal.
      const RsPath rs = motion.solve(scenario.init, scenario.goal);
      if (motion.piece_free(scenario.init, rs)) {
        detail::finish_found(result, {{scenario.init, rs}}, options, motion);
        result.stats.time_to_first_path_s = 0.0;
        return result;
      }
    }
  }
  switch (options.planner) {
    case PlannerKind::arrt:
      return options.hybrid_refine_expansions > 0 ? detail::plan_arrt_then_hybrid(scenario, options)
                                                  : detail::plan_arrt(scenario, options);
    case PlannerKind::hybrid_astar: return detail::plan_hybrid_astar(scenario, options);
    case PlannerKind::portfolio: return detail::plan_portfolio(scenario, options);
    default: return detail::plan_ompl(scenario, options);
  }
}

std::optional<double> manoeuvre_cost_m(const PlanResult& r, double cusp_penalty_m) {
  if (!r.cost_m) return std::nullopt;
  return *r.cost_m + cusp_penalty_m * r.cusps;
}

std::string failure_reason(const PlanResult& r, const PlannerOptions& o) {
  char buf[200];
  switch (r.status) {
    case PlanStatus::found: return "";
    case PlanStatus::invalid_start: return "the initial pose is in collision";
    case PlanStatus::invalid_goal: return "the goal pose is in collision";
    case PlanStatus::no_path:
      if (!r.stats.stopped_by_clock) {
        std::snprintf(buf, sizeof buf, "the search ran out of states after %lld expansions, %.1f s",
                      static_cast<long long>(r.stats.iterations), r.stats.elapsed_s);
        return buf;
      }
      break;  // a later stage ran out of states, an earlier one out of time: the clock decided
    case PlanStatus::timeout: break;
  }
  // The wall clock is a cap: hitting it is its own reason, apart from a count used up,
  // since the same seed may then give another answer on a faster or idler machine.
  if (r.stats.stopped_by_clock)
    std::snprintf(buf, sizeof buf, "timeout (wall clock): the %.1f s cap was reached after %lld iterations",
                  o.time_budget_s, static_cast<long long>(r.stats.iterations));
  else
    std::snprintf(buf, sizeof buf, "no path within %lld iterations (%.1f s)", static_cast<long long>(r.stats.iterations),
                  r.stats.elapsed_s);
  return buf;
}

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::found: return "found";
    case PlanStatus::timeout: return "timeout";
    case PlanStatus::invalid_start: return "invalid_start";
    case PlanStatus::invalid_goal: return "invalid_goal";
    case PlanStatus::no_path: return "no_path";
  }
  return "?";
}

namespace {
constexpr std::pair<PlannerKind, const char*> kPlanners[] = {
    {PlannerKind::arrt, "arrt"},
    {PlannerKind::ompl_rrtconnect, "ompl-rrtconnect"},
    {PlannerKind::ompl_rrtstar, "ompl-rrtstar"},
    {PlannerKind::ompl_informed_rrtstar, "ompl-informed-rrtstar"},
    {PlannerKind::ompl_bitstar, "ompl-bitstar"},
    {PlannerKind::hybrid_astar, "hybrid-astar"},
    {PlannerKind::portfolio, "portfolio"}};
constexpr std::pair<NearestNeighbor, const char*> kNns[] = {
    {NearestNeighbor::euclidean, "euclidean"},
    {NearestNeighbor::reeds_shepp, "reeds_shepp"},
    {NearestNeighbor::reeds_shepp_same_heading, "reeds_shepp_same_heading"}};
constexpr std::pair<Optimization, const char*> kOpts[] = {
    {Optimization::dijkstra, "dijkstra"}, {Optimization::smart, "smart"}, {Optimization::none, "none"}};
constexpr std::pair<RsSolver, const char*> kRsSolvers[] = {{RsSolver::ours, "ours"}, {RsSolver::ompl, "ompl"}};

template <typename E, std::size_t N>
const char* name_of(const std::pair<E, const char*> (&table)[N], E e) {
  for (const auto& [v, n] : table)
    if (v == e) return n;
  return "?";
}
template <typename E, std::size_t N>
std::optional<E> parse_name(const std::pair<E, const char*> (&table)[N], const std::string& s) {
  for (const auto& [v, n] : table)
    if (s == n) return v;
  return std::nullopt;
}
template <typename E, std::size_t N>
std::vector<std::string> names(const std::pair<E, const char*> (&table)[N]) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.emplace_back(entry.second);
  return out;
}
}  // namespace

std::vector<std::string> planner_names() { return names(kPlanners); }
std::vector<std::string> nn_names() { return names(kNns); }
std::vector<std::string> opt_names() { return names(kOpts); }
std::vector<std::string> rs_names() { return names(kRsSolvers); }
const char* to_string(RsSolver k) { return name_of(kRsSolvers, k); }
std::optional<RsSolver> parse_rs(const std::string& s) { return parse_name(kRsSolvers, s); }
const char* to_string(PlannerKind k) { return name_of(kPlanners, k); }
const char* to_string(NearestNeighbor k) { return name_of(kNns, k); }
const char* to_string(Optimization k) { return name_of(kOpts, k); }
std::optional<PlannerKind> parse_planner(const std::string& s) { return parse_name(kPlanners, s); }
std::optional<NearestNeighbor> parse_nn(const std::string& s) { return parse_name(kNns, s); }
std::optional<Optimization> parse_opt(const std::string& s) { return parse_name(kOpts, s); }

}  // namespace parkstack::planner
