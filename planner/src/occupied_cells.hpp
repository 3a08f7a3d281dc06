#pragma once
// Which cells of a square grid over the bounds have a point within r of them (each
// point marks the cells its ball meets when it is added): a quick "no point lies
// within r of here", one bit, before the y-index is searched for one. The
// Accelerated RRT* asks it at every stop of every steer and goal expansion
// (same_node), where the answer is nearly always "none", and the y-index's
// binary search in a bucket of hundreds of nodes cost about a tenth of the
// paper's slot (docs/planner.md, "Scaling"). It only says where to look: the
// y-index still gives the answer. One bit a cell, so the paper's slot's grid
// fits in a few kilobytes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "parkstack/core/obstacles.hpp"

namespace parkstack::planner::detail {

class OccupiedCells {
 public:
  /// Cells of side at least 2 radius_m (> 0), so that a closed ball of that radius
  /// meets at most 2 x 2 of them; wider where the bounds would need more than
  /// kMostCells of them. The side bounds how near a point must be to mark a cell,
  /// not whether the answer is right.
  OccupiedCells(const core::Bounds& bounds, double radius_m)
      : x_min_(bounds.x_min), y_min_(bounds.y_min), reach_m_(radius_m + kWidenM),
        side_m_(std::max(2.0 * radius_m, std::sqrt(bounds.width() * bounds.height() / kMostCells))),
        per_side_(1.0 / side_m_),
        nx_(cells_across(bounds.width())), ny_(cells_across(bounds.height())),
        bits_((static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 63) / 64, 0) {}

  /// Marks every cell from which p is within radius_m: the cells that p's ball
  /// (its box, widened far beyond the rounding of p -+ r) meets. Each point within r
  /// of a query has the query inside its box, and column() and row() are monotone,
  /// so the query's cell is among those it marked. Nodes are added a few thousand
  /// times a plan and asked of millions of times, so the work is done here.
  void add(const Eigen::Vector2d& p) {
    const int i0 = column(p.x() - reach_m_), i1 = column(p.x() + reach_m_);
    const int j0 = row(p.y() - reach_m_), j1 = row(p.y() + reach_m_);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const std::size_t n = bit(i, j);
        bits_[n / 64] |= std::uint64_t{1} << (n % 64);
      }
  }
  /// False only when no point added lies within radius_m of p (|q - p| <= radius_m).
  bool maybe_within(const Eigen::Vector2d& p) const {
    const std::size_t n = bit(column(p.x()), row(p.y()));
    return (bits_[n / 64] >> (n % 64)) & 1U;
  }

 private:
  static constexpr double kWidenM = 1e-9;      // far above a coordinate's rounding, far below a cell
  static constexpr double kMostCells = 1 << 24;  // 2 MB of bits at most
  int cells_across(double extent_m) const { return std::max(1, static_cast<int>(std::ceil(extent_m / side_m_)) + 1); }
  // Clamped to the grid (a pose off the bounds is asked of, never added): a clamp is
  // monotone too, so the cells a ball meets still hold every point in it.
  // Times the side's inverse, not over the side, and clamped before the cast, which
  // then truncates a value >= 0 as floor would: as monotone, and several times faster.
  int cell(double offset_m, int count) const {
    return static_cast<int>(std::clamp(offset_m * per_side_, 0.0, static_cast<double>(count - 1)));
  }
  int column(double x) const { return cell(x - x_min_, nx_); }
  int row(double y) const { return cell(y - y_min_, ny_); }
  std::size_t bit(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i);
  }

  double x_min_, y_min_, reach_m_, side_m_, per_side_;
  int nx_, ny_;
  std::vector<std::uint64_t> bits_;
};

}  // namespace parkstack::planner::detail
