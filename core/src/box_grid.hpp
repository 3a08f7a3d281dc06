#pragma once
// A uniform grid over the scenario's bounds that lists, per cell, the items whose
// box meets it: the collision checker's broad phase, so that a footprint or a
// point is tested against the obstacle edges near it rather than all of them.
#include <cstdint>
#include <span>
#include <vector>

#include "parkstack/core/geometry.hpp"
#include "parkstack/core/obstacles.hpp"

namespace parkstack::core::detail {

class BoxGrid {
 public:
  struct Cell {
    int i, j;
  };
  struct CellRange {
    int i0, i1, j0, j1;  // inclusive
  };

  /// Items are numbered by their place in `boxes`; boxes outside the bounds are
  /// clamped to the border cells (a query inside the bounds cannot meet them
  /// anywhere else).
  BoxGrid(const Bounds& bounds, double cell_m, std::span<const Aabb> boxes);

  Cell cell_of(const Eigen::Vector2d& p) const { return {clamp_i(p.x()), clamp_j(p.y())}; }
  CellRange cells_of(const Aabb& box) const {
    return {clamp_i(box.min.x()), clamp_i(box.max.x()), clamp_j(box.min.y()), clamp_j(box.max.y())};
  }
  std::span<const std::uint32_t> items_in(Cell c) const {
    const Slots at = slots_of(c);
    return {items_.data() + at.begin, items_.data() + at.end};
  }
  /// Where items_in(c) lies in every cell's list, items(): a table kept beside that
  /// list (one entry per slot) is read for a cell's items in one run.
  struct Slots {
    std::uint32_t begin, end;
  };
  Slots slots_of(Cell c) const {
    const auto k = static_cast<std::size_t>(c.j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(c.i);
    return {first_[k], first_[k + 1]};
  }
  std::span<const std::uint32_t> items() const { return items_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cell_m() const { return cell_m_; }

 private:
  int clamp_i(double x) const { return clamp(x - x_min_, nx_); }
  int clamp_j(double y) const { return clamp(y - y_min_, ny_); }
  int clamp(double offset_m, int n) const {
    const double cell = offset_m * per_m_;
    if (!(cell >= 1.0)) return 0;  // also NaN
    return cell >= n - 1 ? n - 1 : static_cast<int>(cell);
  }

  double x_min_ = 0.0, y_min_ = 0.0, cell_m_ = 1.0, per_m_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> first_;  // per cell, where its items start in items_ (and the end)
  std::vector<std::uint32_t> items_;
};

}  // namespace parkstack::core::detail
