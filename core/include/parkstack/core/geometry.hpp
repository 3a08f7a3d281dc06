#pragma once
// Plain 2-D geometry on Eigen vectors: the building blocks of collision,
// distance and scenario validation.
#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace parkstack::core {

struct Aabb {
  Eigen::Vector2d min, max;
  bool overlaps(const Aabb& o) const {
    return min.x() <= o.max.x() && o.min.x() <= max.x() && min.y() <= o.max.y() &&
           o.min.y() <= max.y();
  }
  /// o lies wholly inside (touching included).
  bool contains(const Aabb& o) const {
    return min.x() <= o.min.x() && o.max.x() <= max.x() && min.y() <= o.min.y() && o.max.y() <= max.y();
  }
};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
/// The closest point of segment ab to p: a + t (b - a), t in [0, 1], and its distance.
struct SegmentProjection {
  double t;
  double distance;
};
SegmentProjection project_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b);
/// Distance from p to the closed box [lo, hi]; 0 inside.
double point_box_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& lo,
                          const Eigen::Vector2d& hi);
/// True when segment ab meets the closed box [lo, hi] (touching included).
/// Separating axes, with no division: the box's two and the segment's normal
/// (the collision check's inner loop; was Liang-Barsky clipping, issue 32).
inline bool segment_meets_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                              const Eigen::Vector2d& hi) {
  if (std::max(a.x(), b.x()) < lo.x() || std::min(a.x(), b.x()) > hi.x() || std::max(a.y(), b.y()) < lo.y() ||
      std::min(a.y(), b.y()) > hi.y())
    return false;
  // Every corner strictly on one side of the segment's line: apart.
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const auto side = [&](double x, double y) { return dx * (y - a.y()) - dy * (x - a.x()); };
  const double s0 = side(lo.x(), lo.y()), s1 = side(hi.x(), lo.y()), s2 = side(hi.x(), hi.y()),
               s3 = side(lo.x(), hi.y());
  return !((s0 > 0.0 && s1 > 0.0 && s2 > 0.0 && s3 > 0.0) || (s0 < 0.0 && s1 < 0.0 && s2 < 0.0 && s3 < 0.0));
}
/// Distance between segment ab and the closed box [lo, hi]; 0 when they meet.
double segment_box_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                            const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);
/// True when the closed segments ab and cd share a point.
bool segments_intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& c, const Eigen::Vector2d& d);
/// Crossing-number test; any simple polygon, either orientation.
bool point_in_polygon(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> polygon);
/// Signed area: positive when counter-clockwise.
double polygon_signed_area(std::span<const Eigen::Vector2d> polygon);
using Triangle = std::array<Eigen::Vector2d, 3>;
/// Ear-clipping triangulation of a simple polygon (convex or not, either
/// orientation); triangles come out counter-clockwise.
std::vector<Triangle> triangulate(std::vector<Eigen::Vector2d> polygon);
/// True when no two non-adjacent edges meet and adjacent ones meet only at their shared vertex.
bool polygon_is_simple(std::span<const Eigen::Vector2d> polygon);

/// What clean_polygon removed.
struct PolygonCleanup {
  std::size_t repeated = 0;   // vertices equal to the one before
  bool closing = false;       // a last vertex equal to the first
  std::size_t collinear = 0;  // vertices on the straight line between their neighbours
  bool any() const { return repeated > 0 || closing || collinear > 0; }
};
/// Removes what data as it really is carries and a simple polygon does not:
/// repeated consecutive vertices, a closing vertex equal to the first, and
/// vertices inside a straight run, each within kPolygonCleanTolerance_m. The
/// shape is unchanged. A polygon that folds back on itself or crosses itself
/// is left as it is, for polygon_is_simple to reject.
inline constexpr double kPolygonCleanTolerance_m = 1e-6;
PolygonCleanup clean_polygon(std::vector<Eigen::Vector2d>& polygon);

}  // namespace parkstack::core
