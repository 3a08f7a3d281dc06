#pragma once
// Exact collision and clearance of the car footprint against the obstacles,
// and the swept check along a path.
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "parkstack/core/car.hpp"
#include "parkstack/core/geometry.hpp"
#include "parkstack/core/obstacles.hpp"
#include "parkstack/core/pose.hpp"

namespace parkstack::core {

/// Default bound on how far any footprint corner moves between two checked poses.
inline constexpr double kDefaultSweepStep = 0.05;

/// How the checker finds the obstacle edges near a footprint or point: by testing
/// every edge's box, or from a uniform grid over the bounds (cells the size of the
/// car's corner radius). Both give the same answers, to the bit; `automatic` uses the
/// grid from kGridFromEdges edges on, where it is faster (bench/micro_bench.cpp).
enum class BroadPhase { automatic, every_edge, grid };
inline constexpr std::size_t kGridFromEdges = 24;

namespace detail {
struct ObstacleGrids;
}

class CollisionChecker {
 public:
  CollisionChecker(const CarParams& car, const Bounds& bounds, const Obstacles& obstacles,
                   BroadPhase broad_phase = BroadPhase::automatic);

  /// True when the footprint (with the car's safety margin) touches or overlaps
  /// any obstacle, contains or is contained by one, or is not strictly inside the bounds.
  bool collides(const Pose& pose) const;
  /// The same, given cos and sin of pose.heading (a caller stepping along an arc has them).
  bool collides(const Pose& pose, double cos_heading, double sin_heading) const;
  /// The same test of an oriented box instead of the footprint: the box [lo, hi] in the
  /// frame of frame_pose (x along its heading, y to its left; m). A box that holds
  /// several footprints touches nothing only when none of them does (the planner's
  /// swept check clears a run of poses with one such box).
  bool box_collides(const Pose& frame_pose, double cos_heading, double sin_heading, const Eigen::Vector2d& lo,
                    const Eigen::Vector2d& hi) const;
  /// Distance from the footprint to the nearest obstacle (bounds excluded); 0 when
  /// touching or overlapping; +infinity when there are no obstacles.
  double clearance(const Pose& pose) const;

  /// Distance from a point to the nearest obstacle or edge of the bounds; 0 when
  /// the point is inside an obstacle or not strictly inside the bounds. A disc
  /// about the point with a smaller radius touches nothing (the planner's swept
  /// check skips the poses whose footprint such a disc covers).
  double free_distance(const Eigen::Vector2d& point) const;

  /// The footprint, safety margin included, in the car's frame (m).
  const FootprintBox& footprint() const { return footprint_; }

  /// Checks the poses strictly after `from` up to and including `to`, interpolated
  /// so that no footprint corner moves more than `step_m` between checked poses.
  bool motion_collides(const Pose& from, const Pose& to, double step_m = kDefaultSweepStep) const;
  /// The poses motion_collides checks, in order (for reports on where a motion touches).
  std::vector<Pose> motion_poses(const Pose& from, const Pose& to, double step_m = kDefaultSweepStep) const;
  /// Checks every pose of the path and the motions between consecutive ones.
  bool path_collides(std::span<const Pose> path, double step_m = kDefaultSweepStep) const;

  /// Largest distance from the rear axle to a footprint corner (m).
  double corner_radius() const { return corner_radius_; }

 private:
  struct Edge {
    Eigen::Vector2d a, b;
    Aabb box;
  };
  struct Region {  // a polygon's inside, for containment of the whole footprint
    std::vector<Eigen::Vector2d> points;
    Aabb box;
  };
  // box_collides, given corner_radius: the largest distance from the frame's origin to a
  // corner of the box (the footprint's is known; another box's is worked out when needed).
  bool box_collides_with_radius(const Pose& pose, double cos_heading, double sin_heading, const Eigen::Vector2d& lo,
                                const Eigen::Vector2d& hi, double corner_radius) const;

  CarParams car_;
  FootprintBox footprint_;
  double corner_radius_;
  Bounds bounds_;
  std::vector<Circle> circles_;
  std::vector<Edge> edges_;  // segments and polygon edges
  std::vector<Region> regions_;
  std::shared_ptr<const detail::ObstacleGrids> grids_;  // null: every edge is tested
};

}  // namespace parkstack::core
