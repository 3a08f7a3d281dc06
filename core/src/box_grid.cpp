#include "box_grid.hpp"

#include <algorithm>
#include <cmath>

namespace parkstack::core::detail {

namespace {
constexpr int kMaxCellsPerAxis = 1024;  // bounds a huge scenario's grid to 1M cells
}

BoxGrid::BoxGrid(const Bounds& bounds, double cell_m, std::span<const Aabb> boxes)
    : x_min_(bounds.x_min), y_min_(bounds.y_min) {
  const double longest_m = std::max(bounds.width(), bounds.height());
  cell_m_ = std::max(cell_m, longest_m / kMaxCellsPerAxis);
  per_m_ = 1.0 / cell_m_;
  // At most kMaxCellsPerAxis, at least 1, also for bounds too wide for a double's difference.
  const auto count = [&](double extent_m) {
    const double n = std::ceil(extent_m / cell_m_);
    return n >= 1.0 && n <= kMaxCellsPerAxis ? static_cast<int>(n) : n > kMaxCellsPerAxis ? kMaxCellsPerAxis : 1;
  };
  nx_ = count(bounds.width());
  ny_ = count(bounds.height());
  const auto cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  // Counting sort: count per cell, prefix sums, then fill.
  first_.assign(cells + 1, 0);
  const auto for_each_cell = [&](const Aabb& box, auto&& f) {
    const CellRange r = cells_of(box);
    for (int j = r.j0; j <= r.j1; ++j)
      for (int i = r.i0; i <= r.i1; ++i) f(static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i));
  };
  for (const Aabb& box : boxes) for_each_cell(box, [&](std::size_t k) { ++first_[k + 1]; });
  for (std::size_t k = 0; k < cells; ++k) first_[k + 1] += first_[k];
  items_.resize(first_[cells]);
  std::vector<std::uint32_t> filled(first_.begin(), first_.end() - 1);
  for (std::size_t n = 0; n < boxes.size(); ++n)
    for_each_cell(boxes[n], [&](std::size_t k) { items_[filled[k]++] = static_cast<std::uint32_t>(n); });
}

}  // namespace parkstack::core::detail
