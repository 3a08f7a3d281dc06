#include "parkstack/planner/obstacle_distance_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

#include "parkstack/core/geometry.hpp"

namespace parkstack::planner {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

double inscribed_axle_radius(const core::CarParams& car) {
  const core::FootprintBox b = core::footprint_box(car);
  return std::min({-b.x_min, b.x_max, -b.y_min, b.y_max});
}

ObstacleDistanceGrid::ObstacleDistanceGrid(const core::Scenario& s, double cell_m) : bounds_(s.bounds) {
  const double area = std::max(bounds_.width(), 0.0) * std::max(bounds_.height(), 0.0);
  cell_m_ = std::max(cell_m, std::sqrt(area / static_cast<double>(kMaxCells)));
  columns_ = std::max(1, static_cast<int>(std::ceil(bounds_.width() / cell_m_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(bounds_.height() / cell_m_)));
  const std::size_t n = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  blocked_.assign(n, 0);
  distance_.assign(n, kInfinity);
  block_obstacles(s, inscribed_axle_radius(s.car));
  const auto col = [&](double x) { return std::clamp(static_cast<int>((x - bounds_.x_min) / cell_m_), 0, columns_ - 1); };
  const auto row = [&](double y) { return std::clamp(static_cast<int>((y - bounds_.y_min) / cell_m_), 0, rows_ - 1); };
  settled_.assign(n, 0);
  // The goal's cell is free (the goal pose is), unless cells are coarser than the
  // disc: then it is searched from anyway.
  const std::size_t goal = index(col(s.goal.x), row(s.goal.y));
  distance_[goal] = 0.0;
  enqueue(static_cast<std::uint32_t>(goal), 0.0);
}

double ObstacleDistanceGrid::distance_m(double x, double y) const {
  const double cx = (x - bounds_.x_min) / cell_m_, cy = (y - bounds_.y_min) / cell_m_;
  if (!(cx >= 0.0 && cy >= 0.0 && cx < columns_ && cy < rows_)) return 0.0;  // no knowledge outside
  const double d = settled_distance(index(static_cast<int>(cx), static_cast<int>(cy)));
  return std::max(0.0, d - std::sqrt(2.0) * cell_m_);
}

// A point q of a cell is within half a diagonal of its centre c, so when c is
// closer than (radius - half diagonal) to an obstacle, so is every q closer than
// the radius; and a centre inside a polygon has every q inside it or within half
// a diagonal of an edge. With cells too coarse for that margin nothing is blocked.
void ObstacleDistanceGrid::block_obstacles(const core::Scenario& s, double radius_m) {
  const double reach = radius_m - 0.5 * std::sqrt(2.0) * cell_m_;
  if (reach <= 0.0) return;
  const auto centre = [&](int c, int r) {
    return Eigen::Vector2d{bounds_.x_min + (c + 0.5) * cell_m_, bounds_.y_min + (r + 0.5) * cell_m_};
  };
  // Visits the cells whose centres lie in the box [lo, hi] and blocks those `near` says.
  const auto block_in_box = [&](Eigen::Vector2d lo, Eigen::Vector2d hi,
                                const std::function<bool(const Eigen::Vector2d&)>& near) {
    const int c0 = std::max(0, static_cast<int>(std::floor((lo.x() - bounds_.x_min) / cell_m_)));
    const int r0 = std::max(0, static_cast<int>(std::floor((lo.y() - bounds_.y_min) / cell_m_)));
    const int c1 = std::min(columns_ - 1, static_cast<int>(std::ceil((hi.x() - bounds_.x_min) / cell_m_)));
    const int r1 = std::min(rows_ - 1, static_cast<int>(std::ceil((hi.y() - bounds_.y_min) / cell_m_)));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        if (!blocked_[index(c, r)] && near(centre(c, r))) blocked_[index(c, r)] = 1;
  };
  const Eigen::Vector2d grow{reach, reach};
  for (const core::Circle& o : s.obstacles.circles) {
    const Eigen::Vector2d g{o.radius + reach, o.radius + reach};
    block_in_box(o.center - g, o.center + g, [&](const Eigen::Vector2d& p) { return (p - o.center).norm() - o.radius < reach; });
  }
  const auto block_segment = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    block_in_box(a.cwiseMin(b) - grow, a.cwiseMax(b) + grow,
                 [&](const Eigen::Vector2d& p) { return core::point_segment_distance(p, a, b) < reach; });
  };
  for (const core::Segment& o : s.obstacles.segments) block_segment(o.a, o.b);
  for (const core::Polygon& o : s.obstacles.polygons) {
    if (o.points.empty()) continue;
    Eigen::Vector2d lo = o.points.front(), hi = o.points.front();
    for (std::size_t i = 0; i < o.points.size(); ++i) {
      lo = lo.cwiseMin(o.points[i]);
      hi = hi.cwiseMax(o.points[i]);
      block_segment(o.points[i], o.points[(i + 1) % o.points.size()]);
    }
    block_in_box(lo, hi, [&](const Eigen::Vector2d& p) { return core::point_in_polygon(p, o.points); });
  }
  // The footprint must stay strictly inside the bounds: so must the disc.
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < columns_; ++c) {
      const Eigen::Vector2d p = centre(c, r);
      const double inside = std::min({p.x() - bounds_.x_min, bounds_.x_max - p.x(), p.y() - bounds_.y_min,
                                      bounds_.y_max - p.y()});
      if (inside < reach) blocked_[index(c, r)] = 1;
    }
}

// Dijkstra from the goal's cell, run only as far as the queries need: a cell's
// distance is final once the cell is taken from the queue, and until the asked
// cell has been, the queue is taken on from where the last query left it.
//
// The queue is Dial's, with buckets half a cell wide: a cell taken from bucket b
// has its final distance, since a way through any cell of b, or of a later
// bucket, adds at least a cell (two buckets) to that cell's distance. Each cell's
// distance is then the least of its neighbours' distances plus their steps, as a
// binary heap's Dijkstra makes it, to the bit: the order in which cells of one
// bucket are taken changes no sum and no minimum.
double ObstacleDistanceGrid::settled_distance(std::size_t k) const {
  const double diagonal = std::sqrt(2.0) * cell_m_;
  while (!settled_[k] && queued_ > 0) {
    std::vector<std::uint32_t>& bucket = buckets_[static_cast<std::size_t>(bucket_ % kBuckets)];
    if (taken_ == bucket.size()) {  // on to the next bucket
      bucket.clear();
      taken_ = 0;
      ++bucket_;
      continue;
    }
    const std::uint32_t cell = bucket[taken_++];
    --queued_;
    if (settled_[cell]) continue;  // queued again at a shorter distance, and taken then
    settled_[cell] = 1;
    const double from_d = distance_[cell];
    const int col = static_cast<int>(cell % static_cast<std::uint32_t>(columns_));
    const int row = static_cast<int>(cell / static_cast<std::uint32_t>(columns_));
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if (dr == 0 && dc == 0) continue;
        const int c = col + dc, r = row + dr;
        if (c < 0 || r < 0 || c >= columns_ || r >= rows_ || blocked_[index(c, r)]) continue;
        const double d = from_d + (dr != 0 && dc != 0 ? diagonal : cell_m_);
        if (d < distance_[index(c, r)]) {
          distance_[index(c, r)] = d;
          enqueue(static_cast<std::uint32_t>(index(c, r)), d);
        }
      }
  }
  return distance_[k];  // infinity when the queue ran dry first: no way there
}

void ObstacleDistanceGrid::enqueue(std::uint32_t cell, double d) const {
  const auto b = static_cast<std::int64_t>(d / (0.5 * cell_m_));
  buckets_[static_cast<std::size_t>(b % kBuckets)].push_back(cell);
  ++queued_;
}

}  // namespace parkstack::planner
