#pragma once
// Plans written by hand, as another planner would write them, for a straight
// corridor scenario: poses integrated exactly along arcs and lines.
#include <cmath>
#include <string>
#include <vector>

#include "parkstack/core/path.hpp"
#include "parkstack/core/scenario.hpp"
#include "test_support.hpp"

namespace parkstack::test {

/// A 30 m corridor, the mid-size car (R = 5 m) from (0, 0, 0) to (12, 0, 0);
/// optionally a circle of radius 0.3 m on the line at x = 6.
inline std::string corridor_json(bool obstacle_on_line) {
  return std::string(R"({"name": "corridor", "seed": 1,
  "car": {"length": 4.5, "width": 1.8, "wheelbase": 2.7, "rear_overhang": 0.9, "min_turning_radius": 5.0},
  "bounds": {"x_min": -5, "x_max": 20, "y_min": -6, "y_max": 6},
  "init": {"x": 0, "y": 0, "heading": 0}, "goal": {"x": 12, "y": 0, "heading": 0},
  "circles": [)") + (obstacle_on_line ? R"({"x": 6, "y": 0, "radius": 0.3})" : R"({"x": 6, "y": 5, "radius": 0.3})") + "]}";
}

/// One stretch of constant curvature (1/m) and signed length (m, < 0 in reverse).
struct Stretch {
  double curvature;
  double length_m;
};

/// Poses every step_m along the stretches from `start`; each carries its direction.
inline core::Path integrate(core::Pose start, const std::vector<Stretch>& stretches, double step_m = 0.05) {
  core::Path path;
  path.points.push_back({start, stretches.front().length_m < 0 ? core::Direction::reverse : core::Direction::forward, 0.0});
  for (const auto& st : stretches) {
    const auto dir = st.length_m < 0 ? core::Direction::reverse : core::Direction::forward;
    if (path.points.back().direction != dir) path.points.push_back({start, dir, 0.0});  // a cusp, once per direction
    const int n = static_cast<int>(std::ceil(std::abs(st.length_m) / step_m));
    const core::Pose from = start;
    for (int i = 1; i <= n; ++i) {
      const double u = st.length_m * i / n;
      core::Pose p;
      if (std::abs(st.curvature) < 1e-12) {
        p = {from.x + u * std::cos(from.heading), from.y + u * std::sin(from.heading), from.heading};
      } else {
        const double h = from.heading + st.curvature * u;
        p = {from.x + (std::sin(h) - std::sin(from.heading)) / st.curvature,
             from.y + (std::cos(from.heading) - std::cos(h)) / st.curvature, core::normalize_angle(h)};
      }
      path.points.push_back({p, dir, st.curvature});
      start = p;
    }
  }
  return path;
}

/// The CSV another planner would write: x,y,heading[,direction].
inline std::string to_csv(const core::Path& path, bool with_direction) {
  std::string out = with_direction ? "x,y,heading,direction\n" : "x,y,heading\n";
  char buf[128];
  for (const auto& p : path.points) {
    if (with_direction)
      std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f,%d\n", p.pose.x, p.pose.y, p.pose.heading, static_cast<int>(p.direction));
    else
      std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f\n", p.pose.x, p.pose.y, p.pose.heading);
    out += buf;
  }
  return out;
}

/// Straight from init to the goal.
inline core::Path straight_plan() { return integrate({0, 0, 0}, {{0.0, 12.0}}); }

/// Two S-bends of radius r that come back to the line, then straight on to the goal.
inline core::Path bump_plan(double radius_m) {
  const double k = 1.0 / radius_m, a = 0.5;  // m of arc of each quarter of a bend
  core::Path path = integrate({0, 0, 0}, {{0.0, 2.0}, {k, a}, {-k, 2 * a}, {k, a}, {-k, a}, {k, 2 * a}, {-k, a}});
  const core::Pose end = path.points.back().pose;
  const core::Path rest = integrate({end.x, 0.0, 0.0}, {{0.0, 12.0 - end.x}});
  path.points.insert(path.points.end(), rest.points.begin() + 1, rest.points.end());
  return path;
}

}  // namespace parkstack::test
