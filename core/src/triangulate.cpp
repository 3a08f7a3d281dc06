#include <algorithm>

#include "parkstack/core/geometry.hpp"

namespace parkstack::core {

std::vector<Triangle> triangulate(std::vector<Eigen::Vector2d> poly) {
  std::vector<Triangle> out;
  if (polygon_signed_area(poly) < 0.0) std::reverse(poly.begin(), poly.end());  // counter-clockwise
  auto inside = [](const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   const Eigen::Vector2d& c) {
    return cross(b - a, p - a) >= 0.0 && cross(c - b, p - b) >= 0.0 && cross(a - c, p - c) >= 0.0;
  };
  while (poly.size() > 3) {
    const std::size_t n = poly.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const auto& a = poly[(i + n - 1) % n];
      const auto& b = poly[i];
      const auto& c = poly[(i + 1) % n];
      if (cross(b - a, c - b) <= 0.0) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (std::size_t k = 0; k < n && empty; ++k) {
        if (k == i || k == (i + n - 1) % n || k == (i + 1) % n) continue;
        if (inside(poly[k], a, b, c)) empty = false;
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) {
      // Only collinear runs remain (no ear has area): drop a flat vertex.
      for (std::size_t i = 0; i < n && !clipped; ++i)
        if (cross(poly[i] - poly[(i + n - 1) % n], poly[(i + 1) % n] - poly[i]) == 0.0) {
          poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(i));
          clipped = true;
        }
      if (!clipped) break;
    }
  }
  if (poly.size() == 3 && polygon_signed_area(poly) > 0.0) out.push_back({poly[0], poly[1], poly[2]});
  return out;
}

}  // namespace parkstack::core
