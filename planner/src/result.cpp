#include "parkstack/planner/result.hpp"

#include <cstdio>

namespace parkstack::planner {

double reverse_length_m(const core::Path& path) {
  double reverse_m = 0.0;
  for (std::size_t i = 1; i < path.points.size(); ++i)
    if (path.points[i].direction == core::Direction::reverse && path.points[i - 1].direction == core::Direction::reverse)
      reverse_m += core::distance(path.points[i - 1].pose, path.points[i].pose);
  return reverse_m;
}

std::vector<double> reverse_stretches_m(const core::Path& path) {
  std::vector<double> out;
  bool open = false;
  double forward_m = 0.0;  // since the last reverse chord
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const double chord_m = core::distance(path.points[i - 1].pose, path.points[i].pose);
    if (path.points[i].direction == core::Direction::reverse && path.points[i - 1].direction == core::Direction::reverse) {
      if (!open || forward_m >= kSliverM) out.push_back(0.0), open = true;
      out.back() += chord_m;
      forward_m = 0.0;
    } else if (path.points[i].direction == core::Direction::forward && path.points[i - 1].direction == core::Direction::forward) {
      forward_m += chord_m;
    }
  }
  return out;
}

std::optional<double> manoeuvre_cost_m(const PlanResult& r, const ManoeuvreCost& cost) {
  if (!r.cost_m) return std::nullopt;
  return cost.of(*r.cost_m, cost.reverse_factor != 1.0 ? reverse_length_m(r.path) : 0.0, r.cusps,
                 cost.long_reverse_penalty > 0.0 ? reverse_stretches_m(r.path) : std::vector<double>{});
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

}  // namespace parkstack::planner
