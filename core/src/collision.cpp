#include "parkstack/core/collision.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "box_grid.hpp"

namespace parkstack::core {

namespace detail {
struct ObstacleGrids {
  BoxGrid edges, regions;
  // Per slot of edges.items(), that edge and the least cell its box meets: the
  // footprint check reads a cell's edges in one run, not through an index into the
  // edges and a table of their cells.
  struct CellEdge {
    Eigen::Vector2d a, b;
    Aabb box;
    BoxGrid::Cell first;
  };
  std::vector<CellEdge> cell_edges;
};
}  // namespace detail

namespace {

Aabb aabb_of(std::span<const Eigen::Vector2d> pts) {
  Aabb box{pts[0], pts[0]};
  for (const auto& p : pts) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

// The pose's frame: maps world points into the car frame of the footprint box.
struct CarFrame {
  Eigen::Vector2d origin;
  double c, s;
  explicit CarFrame(const Pose& p) : CarFrame(p, std::cos(p.heading), std::sin(p.heading)) {}
  CarFrame(const Pose& p, double cos_heading, double sin_heading) : origin(p.x, p.y), c(cos_heading), s(sin_heading) {}
  Eigen::Vector2d local(const Eigen::Vector2d& w) const {
    const Eigen::Vector2d d = w - origin;
    return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
  }
};

}  // namespace

CollisionChecker::CollisionChecker(const CarParams& car, const Bounds& bounds, const Obstacles& obstacles,
                                   BroadPhase broad_phase)
    : car_(car),
      footprint_(footprint_box(car)),
      corner_radius_(max_corner_radius(car)),
      bounds_(bounds),
      circles_(obstacles.circles) {
  for (const auto& s : obstacles.segments) {
    const Eigen::Vector2d pts[2] = {s.a, s.b};
    edges_.push_back({s.a, s.b, aabb_of(pts)});
  }
  for (const auto& poly : obstacles.polygons) {
    const std::size_t n = poly.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d pts[2] = {poly.points[i], poly.points[(i + 1) % n]};
      edges_.push_back({pts[0], pts[1], aabb_of(pts)});
    }
    regions_.push_back({poly.points, aabb_of(poly.points)});
  }
  if (broad_phase == BroadPhase::every_edge || (broad_phase == BroadPhase::automatic && edges_.size() < kGridFromEdges))
    return;
  std::vector<Aabb> edge_boxes, region_boxes;
  for (const auto& e : edges_) edge_boxes.push_back(e.box);
  for (const auto& r : regions_) region_boxes.push_back(r.box);
  detail::ObstacleGrids grids{{bounds_, corner_radius_, edge_boxes}, {bounds_, corner_radius_, region_boxes}, {}};
  for (const auto n : grids.edges.items()) {
    const Edge& e = edges_[n];
    grids.cell_edges.push_back({e.a, e.b, e.box, grids.edges.cell_of(e.box.min)});
  }
  grids_ = std::make_shared<const detail::ObstacleGrids>(std::move(grids));
}

bool CollisionChecker::collides(const Pose& pose) const {
  return collides(pose, std::cos(pose.heading), std::sin(pose.heading));
}

bool CollisionChecker::collides(const Pose& pose, double cos_heading, double sin_heading) const {
  return box_collides_with_radius(pose, cos_heading, sin_heading, {footprint_.x_min, footprint_.y_min},
                                  {footprint_.x_max, footprint_.y_max}, corner_radius_);
}

bool CollisionChecker::box_collides(const Pose& frame_pose, double cos_heading, double sin_heading,
                                    const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const {
  // The radius serves only the circles' quick reject.
  const double corner_radius =
      circles_.empty() ? 0.0 : std::hypot(std::max(-lo.x(), hi.x()), std::max(-lo.y(), hi.y()));
  return box_collides_with_radius(frame_pose, cos_heading, sin_heading, lo, hi, corner_radius);
}

bool CollisionChecker::box_collides_with_radius(const Pose& pose, double cos_heading, double sin_heading,
                                                const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                                double corner_radius) const {
  // footprint_corners' arithmetic, for the box [lo, hi]: the footprint's corners to the bit.
  const auto to_world = [&](double lx, double ly) {
    return Eigen::Vector2d{pose.x + cos_heading * lx - sin_heading * ly, pose.y + sin_heading * lx + cos_heading * ly};
  };
  const std::array<Eigen::Vector2d, 4> corners{to_world(lo.x(), lo.y()), to_world(hi.x(), lo.y()),
                                               to_world(hi.x(), hi.y()), to_world(lo.x(), hi.y())};
  for (const auto& c : corners)
    if (!bounds_.contains(c)) return true;

  const CarFrame frame(pose, cos_heading, sin_heading);
  const Eigen::Vector2d axle = pose.position();

  for (const auto& c : circles_) {
    if ((c.center - axle).norm() > corner_radius + c.radius) continue;  // cheap reject
    if (point_box_distance(frame.local(c.center), lo, hi) <= c.radius) return true;
  }

  Aabb car_box{corners[0], corners[0]};
  for (int i = 1; i < 4; ++i) {  // aabb_of, unrolled: this runs for every checked pose
    const auto& p = corners[static_cast<std::size_t>(i)];
    car_box.min = {std::min(car_box.min.x(), p.x()), std::min(car_box.min.y(), p.y())};
    car_box.max = {std::max(car_box.max.x(), p.x()), std::max(car_box.max.y(), p.y())};
  }
  const auto edge_meets = [&](const auto& e) {  // an Edge or a CellEdge
    return e.box.overlaps(car_box) && segment_meets_box(frame.local(e.a), frame.local(e.b), lo, hi);
  };
  // No edge meets the footprint: it is either wholly inside a polygon or wholly
  // outside it, and a polygon that holds it holds its box in the polygon's box.
  const auto region_holds = [&](const Region& r) {
    return r.box.contains(car_box) && point_in_polygon(corners[0], r.points);
  };
  if (!grids_) return std::ranges::any_of(edges_, edge_meets) || std::ranges::any_of(regions_, region_holds);

  const detail::BoxGrid& grid = grids_->edges;
  const auto cells = grid.cells_of(car_box);
  for (int j = cells.j0; j <= cells.j1; ++j)
    for (int i = cells.i0; i <= cells.i1; ++i) {
      const auto slots = grid.slots_of({i, j});
      for (auto k = slots.begin; k < slots.end; ++k) {
        const auto& e = grids_->cell_edges[k];
        // An edge listed in several of these cells is tested in one of them: the
        // least cell that its box and the car's both meet.
        if (i != std::max(e.first.i, cells.i0) || j != std::max(e.first.j, cells.j0)) continue;
        if (edge_meets(e)) return true;
      }
    }
  // A polygon holding corners[0] has it in its box, so it is listed in that corner's cell.
  for (const auto n : grids_->regions.items_in(grids_->regions.cell_of(corners[0])))
    if (region_holds(regions_[n])) return true;
  return false;
}

double CollisionChecker::clearance(const Pose& pose) const {
  const Eigen::Vector2d lo{footprint_.x_min, footprint_.y_min};
  const Eigen::Vector2d hi{footprint_.x_max, footprint_.y_max};
  const CarFrame frame(pose);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& c : circles_)
    best = std::min(best, std::max(0.0, point_box_distance(frame.local(c.center), lo, hi) - c.radius));
  for (const auto& e : edges_)
    best = std::min(best, segment_box_distance(frame.local(e.a), frame.local(e.b), lo, hi));
  if (best > 0.0) {
    const auto corners = footprint_corners(car_, pose);
    for (const auto& r : regions_)
      if (point_in_polygon(corners[0], r.points)) return 0.0;
  }
  return best;
}

double CollisionChecker::free_distance(const Eigen::Vector2d& point) const {
  if (!bounds_.contains(point)) return 0.0;
  double best = std::min({point.x() - bounds_.x_min, bounds_.x_max - point.x(), point.y() - bounds_.y_min,
                          bounds_.y_max - point.y()});
  for (const auto& c : circles_) best = std::min(best, std::max(0.0, (point - c.center).norm() - c.radius));
  const auto nearer = [&](const Edge& e) {
    // An edge no nearer than its box cannot lower the best: skip the exact distance.
    if (point_box_distance(point, e.box.min, e.box.max) >= best) return;
    best = std::min(best, point_segment_distance(point, e.a, e.b));
  };
  const auto holds = [&](const Region& r) {
    return point_box_distance(point, r.box.min, r.box.max) <= 0.0 && point_in_polygon(point, r.points);
  };
  if (!grids_) {
    std::ranges::for_each(edges_, nearer);
    return std::ranges::any_of(regions_, holds) ? 0.0 : best;
  }
  if (std::ranges::any_of(grids_->regions.items_in(grids_->regions.cell_of(point)),
                          [&](std::uint32_t n) { return holds(regions_[n]); }))
    return 0.0;
  // Rings of cells about the point's, outwards: every cell of ring k is at least
  // (k - 1) cells away, and an edge is listed in the cell of its point nearest to
  // this one (or that point is outside the bounds, further than their edge), so
  // the search ends at the first ring that far. The least distance is the same
  // as over every edge, to the bit: a minimum does not depend on the order.
  const detail::BoxGrid& grid = grids_->edges;
  const auto at = grid.cell_of(point);
  const auto visit = [&](int i, int j) {
    if (i < 0 || j < 0 || i >= grid.nx() || j >= grid.ny()) return;
    for (const auto n : grid.items_in({i, j})) nearer(edges_[n]);
  };
  for (int k = 0; k <= std::max(grid.nx(), grid.ny()) && (k - 1) * grid.cell_m() < best; ++k) {
    for (int i = at.i - k; i <= at.i + k; ++i) {
      visit(i, at.j - k);
      if (k > 0) visit(i, at.j + k);
    }
    for (int j = at.j - k + 1; j <= at.j + k - 1; ++j) {
      visit(at.i - k, j);
      visit(at.i + k, j);
    }
  }
  return best;
}

namespace {
// Calls visit(pose) on the poses strictly after `from` up to `to`, spaced so that
// a corner at `corner_radius` moves at most `step_m` between two; stops when visit
// returns true, and says whether it did.
template <typename Visit>
bool visit_motion(const Pose& from, const Pose& to, double step_m, double corner_radius, Visit&& visit) {
  // A corner moves at most |translation| + radius * |rotation| between the two poses.
  const double dtheta = normalize_angle(to.heading - from.heading);
  const double sweep = std::hypot(to.x - from.x, to.y - from.y) + corner_radius * std::abs(dtheta);
  const int n = std::max(1, static_cast<int>(std::ceil(sweep / step_m)));
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const Pose p{from.x + t * (to.x - from.x), from.y + t * (to.y - from.y), from.heading + t * dtheta};
    if (visit(p)) return true;
  }
  return false;
}
}  // namespace

bool CollisionChecker::motion_collides(const Pose& from, const Pose& to, double step_m) const {
  return visit_motion(from, to, step_m, corner_radius_, [&](const Pose& p) { return collides(p); });
}

std::vector<Pose> CollisionChecker::motion_poses(const Pose& from, const Pose& to, double step_m) const {
  std::vector<Pose> out;
  visit_motion(from, to, step_m, corner_radius_, [&](const Pose& p) {
    out.push_back(p);
    return false;
  });
  return out;
}

bool CollisionChecker::path_collides(std::span<const Pose> path, double step_m) const {
  if (path.empty()) return false;
  if (collides(path.front())) return true;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (motion_collides(path[i - 1], path[i], step_m)) return true;
  return false;
}

}  // namespace parkstack::core
