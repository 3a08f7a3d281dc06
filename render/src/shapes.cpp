#include "parkstack/render/shapes.hpp"

#include <cmath>
#include <numbers>

#include "parkstack/core/geometry.hpp"

namespace parkstack::render {

void add_disc(Triangles& out, const Eigen::Vector2d& c, double r, int segments) {
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / segments, a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    out.push_back(c);
    out.push_back(c + r * Eigen::Vector2d(std::cos(a0), std::sin(a0)));
    out.push_back(c + r * Eigen::Vector2d(std::cos(a1), std::sin(a1)));
  }
}

void add_polyline(Triangles& out, const std::vector<Eigen::Vector2d>& pts, double width, bool round_joins) {
  const double h = 0.5 * width;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Eigen::Vector2d d = pts[i] - pts[i - 1];
    const double len = d.norm();
    if (len <= 0.0) continue;
    const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()) * (h / len);
    const Eigen::Vector2d a = pts[i - 1] + n, b = pts[i - 1] - n, c = pts[i] - n, e = pts[i] + n;
    out.insert(out.end(), {a, b, c, a, c, e});
    if (round_joins && i + 1 < pts.size()) add_disc(out, pts[i], h, 8);
  }
}

void add_polygon(Triangles& out, const std::vector<Eigen::Vector2d>& points) {
  for (const auto& t : core::triangulate(points)) out.insert(out.end(), t.begin(), t.end());
}

void add_outline(Triangles& out, std::vector<Eigen::Vector2d> points, double width) {
  if (points.empty()) return;
  points.push_back(points.front());
  add_polyline(out, points, width);
  add_disc(out, points.front(), 0.5 * width, 8);
}

}  // namespace parkstack::render
