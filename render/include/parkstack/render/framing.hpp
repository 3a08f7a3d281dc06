#pragma once
// What the camera shows. The manoeuvre, not the search space: the start and
// goal footprints, the path and the trace, and the obstacles within
// kContextMetres of them (clipped there, so a 40 m wall does not pull the
// camera along), with a margin; never more than the scenario's bounds.
#include <vector>

#include "parkstack/core/path.hpp"
#include "parkstack/core/scenario.hpp"

namespace parkstack::render {

inline constexpr double kContextMetres = 2.5;  // obstacles this near the manoeuvre are shown
inline constexpr double kFrameMarginMetres = 1.0;

/// The poses a frame must show (besides the start and the goal).
struct FrameContent {
  std::vector<Eigen::Vector2d> points;  // path, trace, car positions
};

/// The world rectangle the camera fits: the manoeuvre and what is near it.
core::Bounds manoeuvre_frame(const core::Scenario& scenario, const FrameContent& content);

/// The smallest rectangle holding every point, grown by `margin_m` on each side.
core::Bounds bounds_of(const std::vector<Eigen::Vector2d>& points, double margin_m);

}  // namespace parkstack::render
