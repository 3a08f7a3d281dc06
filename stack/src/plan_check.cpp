#include "parkstack/stack/plan_check.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "parkstack/core/collision.hpp"
#include "parkstack/core/contact.hpp"

namespace parkstack::stack {

namespace {

// The worst offence of a rule by its size (the first, among equals) and how many there were.
struct Offences {
  std::string worst;
  double severity = 0.0;
  int count = 0;
  void add(std::string text, double how_bad = 0.0) {
    if (count++ == 0 || how_bad > severity) {
      worst = std::move(text);
      severity = how_bad;
    }
  }
  void report(const char* rule, std::vector<std::string>& out) const {
    if (count == 0) return;
    std::string line = std::string(rule) + ": " + worst;
    if (count > 1) line += " (the worst of " + std::to_string(count) + ")";
    out.push_back(std::move(line));
  }
};

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

// The arc length of step (i - 1, i), taken as a circular arc through both
// poses: the chord is shorter than the arc by a factor sin(h/2) / (h/2).
double step_length(const core::Path& p, std::size_t i) {
  const double chord = core::distance(p.points[i - 1].pose, p.points[i].pose);
  const double half_turn = 0.5 * std::abs(core::normalize_angle(p.points[i].pose.heading - p.points[i - 1].pose.heading));
  return half_turn < 1e-6 ? chord : chord * half_turn / std::sin(half_turn);
}

}  // namespace

void estimate_curvature(core::Path& path, double min_step_m) {
  auto& pts = path.points;
  std::vector<double> step_k(pts.size(), 0.0);  // curvature of the step (i - 1, i)
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double ds = step_length(path, i);
    if (ds < min_step_m || pts[i].direction != pts[i - 1].direction) continue;
    const double dh = core::normalize_angle(pts[i].pose.heading - pts[i - 1].pose.heading);
    step_k[i] = dh / (static_cast<int>(pts[i].direction) * ds);  // heading changes by k x signed arc length
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const bool starts_piece = i == 0 || pts[i - 1].direction != pts[i].direction || step_length(path, i) < min_step_m;
    pts[i].curvature = starts_piece ? (i + 1 < pts.size() ? step_k[i + 1] : 0.0) : step_k[i];
  }
}

PlanCheck check_plan(const core::Scenario& s, const core::Path& path, const PlanCheckLimits& lim) {
  PlanCheck out;
  if (path.points.empty()) {
    out.reasons.push_back("empty: the plan has no poses");
    return out;
  }
  const auto& pts = path.points;
  const auto& tol = s.goal_tolerance;

  Offences start, spacing, heading, curvature, collision, goal;
  const core::Pose& first = pts.front().pose;
  const double d0 = core::distance(first, s.init), h0 = core::heading_difference(first.heading, s.init.heading);
  if (d0 > tol.position_m || h0 > tol.heading_rad)
    start.add(fmt("first pose %.3f m / %.4f rad from init (tolerance %.3f m / %.4f rad)", d0, h0, tol.position_m,
                  tol.heading_rad), d0);

  const double k_limit = s.car.max_curvature();
  const double k_allowed = k_limit * (1.0 + lim.curvature_tolerance) + lim.curvature_tolerance_abs_per_m;
  std::size_t piece_start = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const auto& a = pts[i - 1];
    const auto& b = pts[i];
    const double ds = step_length(path, i);
    const std::string at = "at pose " + std::to_string(i);
    if (ds > lim.max_spacing_m)
      spacing.add(fmt("%.3f m between poses %.0f and %.0f > %.3f m", ds, double(i - 1), double(i), lim.max_spacing_m), ds);
    if (a.direction != b.direction) piece_start = i;
    if (ds < lim.min_step_m) {
      const double jump = core::heading_difference(a.pose.heading, b.pose.heading);
      if (jump > lim.heading_tolerance_rad && a.direction == b.direction)
        heading.add(fmt("heading jumps by %.3f rad without moving ", jump) + at, jump);
      continue;
    }
    // A circular arc's chord points along the mean of its end headings.
    const double chord = std::atan2(b.pose.y - a.pose.y, b.pose.x - a.pose.x);
    const double mean = a.pose.heading + 0.5 * core::normalize_angle(b.pose.heading - a.pose.heading);
    const double expected = b.direction == core::Direction::forward ? chord : chord + std::numbers::pi;
    const double off = core::heading_difference(mean, expected);
    if (off > lim.heading_tolerance_rad)
      heading.add(fmt("heading %.3f rad is %.3f rad off the ", core::normalize_angle(mean), off) +
                      (b.direction == core::Direction::forward ? "forward" : "reverse") + " motion " + at,
                  off);

    // Curvature over a window of at least curvature_window_m ending at i, within the piece.
    double arc = 0.0, turn = 0.0;
    std::size_t j = i;
    while (j > piece_start && arc < lim.curvature_window_m) {
      arc += step_length(path, j);
      turn += core::normalize_angle(pts[j].pose.heading - pts[j - 1].pose.heading);
      --j;
    }
    if (arc >= lim.min_step_m) {
      const double k = std::abs(turn) / arc;
      if (k > k_allowed) curvature.add(fmt("%.3f 1/m > limit %.3f 1/m ", k, k_limit) + at, k);
    }
  }

  // Collision by penetration depth: the pose and the obstacle of the deepest
  // contact are named, whichever came first along the path.
  const core::CollisionChecker checker(s.car, s.bounds, s.obstacles);
  auto at_pose = [&](const core::Pose& p) {
    return fmt("(%.3f, %.3f, %.3f)", p.x + s.origin_offset.x(), p.y + s.origin_offset.y(), p.heading);
  };
  auto deepest_at = [&](const core::Pose& p) -> std::optional<core::Contact> {
    const auto found = core::contacts(s.car, s.bounds, s.obstacles, p);
    return found.empty() ? std::nullopt : std::optional(found.front());
  };
  auto hit = [&](std::size_t i, const core::Pose& p) {
    const auto contact = deepest_at(p);
    collision.add("at pose " + std::to_string(i) + " " + at_pose(p) + " the car touches " +
                      (contact ? core::describe(*contact) : std::string("an obstacle")),
                  contact ? contact->depth_m : 0.0);
  };
  // Touching only between two poses: the deepest of the poses the swept check tried.
  auto hit_between = [&](std::size_t i) {
    std::optional<core::Contact> deepest;
    core::Pose where = pts[i].pose;
    for (const core::Pose& p : checker.motion_poses(pts[i - 1].pose, pts[i].pose, lim.sweep_step_m))
      if (const auto contact = deepest_at(p); contact && (!deepest || contact->depth_m > deepest->depth_m)) {
        deepest = contact;
        where = p;
      }
    collision.add("between poses " + std::to_string(i - 1) + " and " + std::to_string(i) + ", at " + at_pose(where) +
                      ", the car touches " + (deepest ? core::describe(*deepest) : std::string("an obstacle")),
                  deepest ? deepest->depth_m : 0.0);
  };
  if (checker.collides(first)) hit(0, first);
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (checker.collides(pts[i].pose))
      hit(i, pts[i].pose);
    else if (checker.motion_collides(pts[i - 1].pose, pts[i].pose, lim.sweep_step_m))
      hit_between(i);

  const core::Pose& last = pts.back().pose;
  const double d1 = core::distance(last, s.goal), h1 = core::heading_difference(last.heading, s.goal.heading);
  if (d1 > tol.position_m || h1 > tol.heading_rad)
    goal.add(fmt("last pose %.3f m / %.4f rad from the goal (tolerance %.3f m / %.4f rad)", d1, h1, tol.position_m,
                 tol.heading_rad), d1);

  start.report("start", out.reasons);
  spacing.report("spacing", out.reasons);
  heading.report("heading", out.reasons);
  curvature.report("curvature", out.reasons);
  collision.report("collision", out.reasons);
  goal.report("goal", out.reasons);
  out.pass = out.reasons.empty();
  return out;
}

}  // namespace parkstack::stack
