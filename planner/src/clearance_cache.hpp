#pragma once
// A lower bound of CollisionChecker::free_distance, cached on a grid over the
// bounds: a cell keeps the exact distance at its centre, computed the first time
// the cell is asked, and a point in the cell is at least that, less half the
// cell's diagonal, from every obstacle (the distance to a set moves no faster than
// the point). Hybrid A* asks about the same few square metres again and again:
// there an exact query (60-110 ns with the box grid) becomes a look-up.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>

#include <Eigen/Core>

#include "parkstack/core/collision.hpp"
#include "parkstack/core/obstacles.hpp"

namespace parkstack::planner::detail {

class ClearanceCache {
 public:
  /// Cells of at least min_cell_m, coarser where the bounds would need more than max_cells.
  ClearanceCache(const core::CollisionChecker& checker, const core::Bounds& bounds, double min_cell_m = 0.1,
                 std::size_t max_cells = 2'000'000)
      : checker_(checker), bounds_(bounds) {
    const double area = std::max(bounds.width() * bounds.height(), 0.0);
    cell_m_ = std::max(min_cell_m, std::sqrt(area / static_cast<double>(max_cells)));
    nx_ = static_cast<std::size_t>(std::ceil(bounds.width() / cell_m_));
    ny_ = static_cast<std::size_t>(std::ceil(bounds.height() / cell_m_));
    // A hair more than half the diagonal, for the rounding of the centre's distance.
    loss_m_ = 0.5 * std::sqrt(2.0) * cell_m_ + 1e-9;
    // Zeroed by calloc, which for a block this large maps zero pages the system
    // fills only where a cell is first written: a search asks a few square metres
    // of a car park, so writing a whole "unknown" grid (16 MB) cost more than the
    // search on a large lot (docs/planner.md, "Scaling").
    distance_.reset(static_cast<double*>(std::calloc(nx_ * ny_, sizeof(double))));
    if (!distance_) throw std::bad_alloc();
  }

  /// At most checker.free_distance(p); 0 outside the bounds, as free_distance says there.
  double lower_bound(const Eigen::Vector2d& p) {
    if (!bounds_.contains(p)) return 0.0;
    const auto ix = std::min(nx_ - 1, static_cast<std::size_t>((p.x() - bounds_.x_min) / cell_m_));
    const auto iy = std::min(ny_ - 1, static_cast<std::size_t>((p.y() - bounds_.y_min) / cell_m_));
    double& d = distance_.get()[iy * nx_ + ix];
    if (d == kUnknown) {
      const Eigen::Vector2d centre{bounds_.x_min + (static_cast<double>(ix) + 0.5) * cell_m_,
                                   bounds_.y_min + (static_cast<double>(iy) + 0.5) * cell_m_};
      // A centre that touches keeps a distance above 0, so that it is not asked
      // again; still a lower bound, as loss_m_ is far larger.
      d = std::max(checker_.free_distance(centre), kTouching);
    }
    return d - loss_m_;
  }

 private:
  static constexpr double kUnknown = 0.0;      // calloc's zero
  static constexpr double kTouching = 1e-300;  // stored for a distance of 0
  struct Free {
    void operator()(double* p) const { std::free(p); }
  };
  const core::CollisionChecker& checker_;
  core::Bounds bounds_;
  double cell_m_ = 0.1, loss_m_ = 0.0;
  std::size_t nx_ = 1, ny_ = 1;
  std::unique_ptr<double[], Free> distance_;
};

}  // namespace parkstack::planner::detail
