#include "parkstack/render/framing.hpp"

#include <algorithm>
#include <limits>

#include "parkstack/core/car.hpp"

namespace parkstack::render {

namespace {

using V = Eigen::Vector2d;

core::Bounds grown(core::Bounds b, double m) { return {b.x_min - m, b.x_max + m, b.y_min - m, b.y_max + m}; }

bool overlaps(const core::Bounds& a, const core::Bounds& b) {
  return a.x_min <= b.x_max && b.x_min <= a.x_max && a.y_min <= b.y_max && b.y_min <= a.y_max;
}

core::Bounds intersection(const core::Bounds& a, const core::Bounds& b) {
  return {std::max(a.x_min, b.x_min), std::min(a.x_max, b.x_max), std::max(a.y_min, b.y_min), std::min(a.y_max, b.y_max)};
}

core::Bounds united(const core::Bounds& a, const core::Bounds& b) {
  return {std::min(a.x_min, b.x_min), std::max(a.x_max, b.x_max), std::min(a.y_min, b.y_min), std::max(a.y_max, b.y_max)};
}

std::vector<core::Bounds> obstacle_boxes(const core::Obstacles& o) {
  std::vector<core::Bounds> out;
  for (const auto& c : o.circles) out.push_back(grown(bounds_of({c.center}, 0.0), c.radius));
  for (const auto& s : o.segments) out.push_back(bounds_of({s.a, s.b}, 0.0));
  for (const auto& p : o.polygons) out.push_back(bounds_of(p.points, 0.0));
  return out;
}

}  // namespace

core::Bounds bounds_of(const std::vector<V>& points, double margin_m) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  core::Bounds b{inf, -inf, inf, -inf};
  for (const auto& p : points) b = united(b, {p.x(), p.x(), p.y(), p.y()});
  return grown(b, margin_m);
}

core::Bounds manoeuvre_frame(const core::Scenario& s, const FrameContent& content) {
  std::vector<V> points = content.points;
  const core::CarParams body = core::without_margin(s.car);
  for (const core::Pose& p : {s.init, s.goal})
    for (const auto& corner : core::footprint_corners(body, p)) points.push_back(corner);
  core::Bounds frame = bounds_of(points, 0.0);
  const core::Bounds context = grown(frame, kContextMetres);
  for (const auto& box : obstacle_boxes(s.obstacles))
    if (overlaps(box, context)) frame = united(frame, intersection(box, context));
  frame = grown(frame, kFrameMarginMetres);
  // Inside the scenario's bounds where they overlap (a plan may leave them only by its footprint's margin).
  if (overlaps(frame, s.bounds)) frame = intersection(frame, grown(s.bounds, kFrameMarginMetres));
  return frame;
}

}  // namespace parkstack::render
