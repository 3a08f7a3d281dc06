#include "parkstack/core/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace parkstack::core {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

SegmentProjection project_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return {t, (a + t * ab - p).norm()};
}

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  return project_on_segment(p, a, b).distance;
}

double point_box_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& lo,
                          const Eigen::Vector2d& hi) {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return std::sqrt(dx * dx + dy * dy);
}

double segment_box_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                            const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  if (segment_meets_box(a, b, lo, hi)) return 0.0;
  // Disjoint convex sets: the closest pair has a vertex of one of them.
  double d = std::min(point_box_distance(a, lo, hi), point_box_distance(b, lo, hi));
  const Eigen::Vector2d corners[4] = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  for (const auto& c : corners) d = std::min(d, point_segment_distance(c, a, b));
  return d;
}

namespace {
int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double v = cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}
bool on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
}  // namespace

bool segments_intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

bool point_in_polygon(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> polygon) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

double polygon_signed_area(std::span<const Eigen::Vector2d> polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) twice += cross(polygon[j], polygon[i]);
  return 0.5 * twice;
}

PolygonCleanup clean_polygon(std::vector<Eigen::Vector2d>& polygon) {
  PolygonCleanup out;
  const double tol = kPolygonCleanTolerance_m;
  std::vector<Eigen::Vector2d> kept;
  for (const auto& p : polygon) {
    if (!kept.empty() && (p - kept.back()).norm() <= tol) {
      ++out.repeated;
      continue;
    }
    kept.push_back(p);
  }
  if (kept.size() > 1 && (kept.back() - kept.front()).norm() <= tol) {
    kept.pop_back();
    out.closing = true;
  }
  // A vertex strictly between its neighbours on their line adds nothing; one
  // where the boundary turns back (a spike) is a fold, not a straight run.
  for (bool removed = true; removed && kept.size() > 3;) {
    removed = false;
    for (std::size_t i = 0; i < kept.size() && kept.size() > 3; ++i) {
      const auto& a = kept[(i + kept.size() - 1) % kept.size()];
      const auto& b = kept[i];
      const auto& c = kept[(i + 1) % kept.size()];
      const Eigen::Vector2d ac = c - a;
      const double off_line = std::abs(cross(ac, b - a)) / ac.norm();
      if (off_line <= tol && (b - a).dot(ac) > 0.0 && (c - b).dot(ac) > 0.0) {
        kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(i));
        ++out.collinear;
        removed = true;
      }
    }
  }
  polygon = std::move(kept);
  return out;
}

bool polygon_is_simple(std::span<const Eigen::Vector2d> polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % n];
    if (a == b) return false;
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto& c = polygon[j];
      const auto& d = polygon[(j + 1) % n];
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (adjacent) {
        // Adjacent edges may only share their common vertex: reject folding back.
        const Eigen::Vector2d& shared = (j == i + 1) ? b : a;
        const Eigen::Vector2d& p = (j == i + 1) ? a : b;
        const Eigen::Vector2d& q = (j == i + 1) ? d : c;
        if (cross(p - shared, q - shared) == 0.0 && (p - shared).dot(q - shared) > 0.0) return false;
        continue;
      }
      if (segments_intersect(a, b, c, d)) return false;
    }
  }
  return true;
}

}  // namespace parkstack::core
