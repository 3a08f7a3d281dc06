#pragma once
// Hybrid A*'s "holonomic-with-obstacles" heuristic (Dolgov et al. 2008): the
// 8-connected grid distance from the goal around the obstacles, each grown by
// the radius of the largest disc about the rear axle that the footprint holds.
#include <array>
#include <cstdint>
#include <vector>

#include "parkstack/core/scenario.hpp"

namespace parkstack::planner {

class ObstacleDistanceGrid {
 public:
  /// Cells of cell_m (coarsened when the bounds would need more than
  /// kMaxCells), distances from the goal's cell by Dijkstra, worked out as far
  /// as the queries need: a search on a large car park asks of a part of it.
  /// Not for several threads at once (a query may go on with the Dijkstra).
  ObstacleDistanceGrid(const core::Scenario& s, double cell_m);

  /// The distance the rear axle must travel from (x, y) to the goal, as the grid
  /// sees it, less one cell diagonal for where in their cells the two points lie;
  /// infinity where the grid has no way (then no free path has one either).
  /// An estimate: an 8-connected path can be up to 8 % longer than a straight one.
  double distance_m(double x, double y) const;

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  double cell_m() const { return cell_m_; }
  /// A cell is blocked only when every point in it is closer to an obstacle (or
  /// to the bounds) than the disc's radius, so no free pose has its axle there.
  bool blocked(int col, int row) const { return blocked_[index(col, row)] != 0; }
  /// Grid distance between the centres of the goal's cell and this one (m).
  double cell_distance_m(int col, int row) const { return settled_distance(index(col, row)); }

  static constexpr long kMaxCells = 4'000'000;

 private:
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(col);
  }
  void block_obstacles(const core::Scenario& s, double radius_m);
  double settled_distance(std::size_t cell) const;

  core::Bounds bounds_;
  double cell_m_;
  int columns_ = 0, rows_ = 0;
  std::vector<unsigned char> blocked_;
  // The Dijkstra's state, taken on by the const queries (settled_distance). The
  // queue is Dial's: buckets half a cell wide, a ring of kBuckets of them (a step
  // adds one cell or one diagonal, so every push lands one to three buckets on).
  static constexpr int kBuckets = 4;
  mutable std::vector<double> distance_;       // final where settled_, else the best so far
  mutable std::vector<unsigned char> settled_;
  mutable std::array<std::vector<std::uint32_t>, kBuckets> buckets_;
  mutable std::int64_t bucket_ = 0;  // the bucket being taken, counted from the goal's
  mutable std::size_t taken_ = 0;    // how many of its cells are
  mutable std::size_t queued_ = 0;   // cells in the ring, not yet taken
  void enqueue(std::uint32_t cell, double d) const;
};

/// Radius of the largest disc about the rear-axle midpoint inside the footprint
/// (safety margin included).
double inscribed_axle_radius(const core::CarParams& car);

}  // namespace parkstack::planner
