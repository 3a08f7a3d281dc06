#include "parkstack/core/agents.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace parkstack::core {

namespace {
constexpr std::array<std::pair<AgentKind, std::string_view>, 3> kKindNames = {
    {{AgentKind::pedestrian, "pedestrian"}, {AgentKind::cyclist, "cyclist"}, {AgentKind::car, "car"}}};

double leg_heading(const AgentWaypoint& from, const AgentWaypoint& to) {
  const Eigen::Vector2d d = to.position - from.position;
  const double along = std::atan2(d.y(), d.x());
  return normalize_angle(to.reverse ? along + std::numbers::pi : along);
}
}  // namespace

std::string_view agent_kind_name(AgentKind kind) {
  for (const auto& [k, name] : kKindNames)
    if (k == kind) return name;
  return "?";
}

std::optional<AgentKind> agent_kind_from_name(std::string_view name) {
  for (const auto& [k, n] : kKindNames)
    if (n == name) return k;
  return std::nullopt;
}

AgentState agent_state(const Agent& a, double elapsed_s) {
  AgentState out;
  const auto& w = a.waypoints;
  out.pose = {w.front().position.x(), w.front().position.y(), a.heading_rad};
  if (elapsed_s <= 0.0) return out;
  double t = elapsed_s;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i > 0) {
      const double length = (w[i].position - w[i - 1].position).norm();
      const double leg_s = length / w[i].speed_mps;
      out.pose.heading = leg_heading(w[i - 1], w[i]);
      if (t < leg_s) {
        const Eigen::Vector2d p = w[i - 1].position + (t / leg_s) * (w[i].position - w[i - 1].position);
        out.pose.x = p.x();
        out.pose.y = p.y();
        out.speed_mps = w[i].speed_mps;
        return out;
      }
      t -= leg_s;
      out.pose.x = w[i].position.x();
      out.pose.y = w[i].position.y();
    }
    if (t < w[i].wait_s) return out;
    t -= w[i].wait_s;
  }
  out.present = !a.leaves;
  return out;
}

double agent_duration_s(const Agent& a) {
  double total = 0.0;
  const auto& w = a.waypoints;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i > 0) total += (w[i].position - w[i - 1].position).norm() / w[i].speed_mps;
    total += w[i].wait_s;
  }
  return total;
}

Obstacles agent_outline(const Agent& a, const Pose& pose) {
  Obstacles out;
  if (a.kind == AgentKind::pedestrian) {
    out.circles.push_back({pose.position(), a.radius_m});
    return out;
  }
  const Eigen::Vector2d along(std::cos(pose.heading), std::sin(pose.heading));
  const Eigen::Vector2d side(-along.y(), along.x());
  const Eigen::Vector2d l = 0.5 * a.length_m * along, s = 0.5 * a.width_m * side;
  const Eigen::Vector2d c = pose.position();
  out.polygons.push_back({{c - l - s, c + l - s, c + l + s, c - l + s}});
  return out;
}

double agent_bounding_radius(const Agent& a) {
  return a.kind == AgentKind::pedestrian ? a.radius_m : 0.5 * std::hypot(a.length_m, a.width_m);
}

bool trigger_holds(const AgentTrigger& trigger, double t_s, const Pose& ego, int gear) {
  switch (trigger.kind) {
    case AgentTrigger::Kind::time: return t_s >= trigger.time_s;
    case AgentTrigger::Kind::ego_near: return (ego.position() - trigger.point).norm() <= trigger.distance_m;
    case AgentTrigger::Kind::ego_gear: return gear == trigger.gear;
  }
  return false;
}

}  // namespace parkstack::core
