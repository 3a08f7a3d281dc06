#pragma once
// Ear-clipping triangulation of a simple polygon (convex or not, either orientation).
#include <array>
#include <vector>

#include <Eigen/Core>

namespace parkstack::sim::detail {

std::vector<std::array<Eigen::Vector2d, 3>> triangulate(std::vector<Eigen::Vector2d> polygon);

}  // namespace parkstack::sim::detail
