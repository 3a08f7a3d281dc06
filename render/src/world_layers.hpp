#pragma once
// The scene's world-space layers as triangle batches, for one camera: widths
// are given in pixels (times the UI scale) and turned into metres, so lines
// look the same at any zoom and in every inset.
#include <utility>
#include <vector>

#include "parkstack/core/scenario.hpp"
#include "parkstack/render/canvas.hpp"
#include "parkstack/render/scene.hpp"
#include "parkstack/render/shapes.hpp"

namespace parkstack::render {

using Batches = std::vector<std::pair<Triangles, Rgba>>;

/// Metres per pixel at the camera's zoom, times the UI scale: how thick a "1 px" line is drawn.
struct Pen {
  double metres_per_px;
  double m(double px) const { return px * metres_per_px; }
};

/// Which of the scene's layers hold anything (what the legend lists), in the palette's order.
std::vector<Layer> drawn_layers(const core::Scenario& scenario, const SceneLayers& plan, bool tree_drawn,
                                const SceneLayers& frame);

/// The positions where the path changes direction.
std::vector<Eigen::Vector2d> cusps_of(const core::Path& path);

/// Drawn in every frame: the scenario's bounds and obstacles, start and goal, the tree and the paths.
Batches plan_batches(const core::Scenario& scenario, const SceneLayers& plan, const Pen& pen);
/// What moves: the trace so far, the car (translucent, outlined), the lookahead point.
Batches frame_batches(const core::Scenario& scenario, const SceneLayers& frame, const Pen& pen);
/// Grid lines every `step_m` over the bounds.
Batches grid_batches(const core::Bounds& visible, double step_m, const Pen& pen);

void draw(Canvas& canvas, const Camera& camera, const Batches& batches);

}  // namespace parkstack::render
