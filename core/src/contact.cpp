#include "parkstack/core/contact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>

#include "parkstack/core/geometry.hpp"

namespace parkstack::core {

namespace {

// Overlap of two convex point sets along one axis; negative when they are apart.
double axis_overlap(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b, const Eigen::Vector2d& axis) {
  double a_lo = std::numeric_limits<double>::infinity(), a_hi = -a_lo, b_lo = a_lo, b_hi = -a_lo;
  for (const auto& p : a) {
    a_lo = std::min(a_lo, p.dot(axis));
    a_hi = std::max(a_hi, p.dot(axis));
  }
  for (const auto& p : b) {
    b_lo = std::min(b_lo, p.dot(axis));
    b_hi = std::max(b_hi, p.dot(axis));
  }
  return std::min(a_hi, b_hi) - std::max(a_lo, b_lo);
}

// Separating-axis test of two convex polygons (a segment is a two-point one):
// the least overlap over the edge normals of both, or nullopt when apart.
std::optional<double> convex_depth(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b) {
  double depth = std::numeric_limits<double>::infinity();
  for (const auto poly : {a, b}) {
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d edge = poly[(i + 1) % n] - poly[i];
      if (edge.squaredNorm() == 0.0) continue;
      const Eigen::Vector2d axis = Eigen::Vector2d(-edge.y(), edge.x()).normalized();
      const double overlap = axis_overlap(a, b, axis);
      if (overlap < 0.0) return std::nullopt;
      depth = std::min(depth, overlap);
    }
  }
  return depth;
}

// A circle against the footprint box, in the car frame.
std::optional<double> circle_depth(const Eigen::Vector2d& c, double r, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const double outside = point_box_distance(c, lo, hi);
  if (outside > r) return std::nullopt;
  if (outside > 0.0) return r - outside;
  const double inside = std::min({c.x() - lo.x(), hi.x() - c.x(), c.y() - lo.y(), hi.y() - c.y()});
  return r + inside;
}

}  // namespace

std::vector<Contact> contacts(const CarParams& car, const Bounds& bounds, const Obstacles& obstacles, const Pose& pose) {
  std::vector<Contact> out;
  const auto corners = footprint_corners(car, pose);
  const std::span<const Eigen::Vector2d> body(corners);

  double outside = -1.0;
  for (const auto& c : corners)
    if (!bounds.contains(c))
      outside = std::max({outside, bounds.x_min - c.x(), c.x() - bounds.x_max, bounds.y_min - c.y(), c.y() - bounds.y_max, 0.0});
  if (outside >= 0.0) out.push_back({"/bounds", outside});

  const FootprintBox box = footprint_box(car);
  const Eigen::Vector2d lo{box.x_min, box.y_min}, hi{box.x_max, box.y_max};
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  auto local = [&](const Eigen::Vector2d& w) {
    const Eigen::Vector2d d = w - pose.position();
    return Eigen::Vector2d{c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
  };
  for (std::size_t i = 0; i < obstacles.circles.size(); ++i) {
    const Circle& circle = obstacles.circles[i];
    if (const auto d = circle_depth(local(circle.center), circle.radius, lo, hi))
      out.push_back({"/circles/" + std::to_string(i), *d});
  }
  for (std::size_t i = 0; i < obstacles.segments.size(); ++i) {
    const std::array<Eigen::Vector2d, 2> seg{obstacles.segments[i].a, obstacles.segments[i].b};
    if (const auto d = convex_depth(body, seg)) out.push_back({"/segments/" + std::to_string(i), *d});
  }
  for (std::size_t i = 0; i < obstacles.polygons.size(); ++i) {
    std::optional<double> deepest;
    for (const Triangle& t : triangulate(obstacles.polygons[i].points))
      if (const auto d = convex_depth(body, t)) deepest = std::max(deepest.value_or(0.0), *d);
    if (deepest) out.push_back({"/polygons/" + std::to_string(i), *deepest});
  }
  std::stable_sort(out.begin(), out.end(), [](const Contact& a, const Contact& b) { return a.depth_m > b.depth_m; });
  return out;
}

std::string describe(const Contact& contact) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " by %.3f m", contact.depth_m);
  return contact.obstacle + buf;
}

}  // namespace parkstack::core
