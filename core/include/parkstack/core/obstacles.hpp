#pragma once
// Obstacles and the search-space bounds.
#include <vector>

#include <Eigen/Core>

namespace parkstack::core {

struct Circle {
  Eigen::Vector2d center{0.0, 0.0};
  double radius = 0.0;
};

struct Segment {
  Eigen::Vector2d a{0.0, 0.0};
  Eigen::Vector2d b{0.0, 0.0};
};

/// A simple polygon (convex or not), closed implicitly; either orientation.
struct Polygon {
  std::vector<Eigen::Vector2d> points;
};

struct Obstacles {
  std::vector<Circle> circles;
  std::vector<Segment> segments;
  std::vector<Polygon> polygons;

  bool empty() const { return circles.empty() && segments.empty() && polygons.empty(); }
};

struct Bounds {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;

  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
  bool contains(const Eigen::Vector2d& p) const {
    return p.x() > x_min && p.x() < x_max && p.y() > y_min && p.y() < y_max;
  }
};

}  // namespace parkstack::core
