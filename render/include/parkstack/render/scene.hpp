#pragma once
// The scene of a parking run, drawn from core types only: obstacles, goal,
// the planner's tree (gray), the path before optimisation (orange) and after
// (blue forward, purple reverse, cusps red), the executed trace (green), the
// car with its wheels, the lookahead point, a legend, a metre scale bar and a HUD.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "parkstack/core/path.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/render/canvas.hpp"

namespace parkstack::render {

struct SceneLayers {
  std::vector<std::vector<core::Pose>> tree;
  core::Path path_before_opt;
  core::Path path;
  std::vector<core::Pose> trace;            // driven so far
  std::optional<core::Pose> car;            // where to draw the car
  double steer_rad = 0.0;                   // its front wheels' angle
  std::optional<Eigen::Vector2d> lookahead;
  std::vector<std::string> hud;             // lines at the top left
  std::optional<bool> verdict;              // a PASS / FAIL banner
  std::string title;
};

namespace colours {
inline constexpr Rgba background{0.97f, 0.97f, 0.95f, 1.0f};
inline constexpr Rgba obstacle{0.25f, 0.25f, 0.28f, 1.0f};
inline constexpr Rgba goal{0.0f, 0.6f, 0.2f, 1.0f};
inline constexpr Rgba tree{0.6f, 0.6f, 0.6f, 0.5f};
inline constexpr Rgba before_opt{1.0f, 0.55f, 0.0f, 1.0f};
inline constexpr Rgba forward{0.1f, 0.3f, 0.9f, 1.0f};
inline constexpr Rgba reverse{0.6f, 0.1f, 0.75f, 1.0f};
inline constexpr Rgba cusp{0.9f, 0.0f, 0.0f, 1.0f};
inline constexpr Rgba trace{0.0f, 0.7f, 0.3f, 1.0f};
inline constexpr Rgba car{0.15f, 0.2f, 0.45f, 0.85f};
inline constexpr Rgba lookahead{1.0f, 0.2f, 0.1f, 1.0f};
}  // namespace colours

/// Renders many frames of one scenario and plan: the scenario and the plan's
/// layers (tree, paths) are built once; each frame adds the trace, the car,
/// the lookahead point, the HUD and the verdict of its own layers.
class SceneRenderer {
 public:
  SceneRenderer(GlContext& context, const core::Scenario& scenario, const SceneLayers& plan, int width = 1280,
                int height = 720);
  ~SceneRenderer();
  Image render(const SceneLayers& frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Draws the scene with the scenario's camera at width x height pixels.
Image render_scene(GlContext& context, const core::Scenario& scenario, const SceneLayers& layers, int width = 1280,
                   int height = 720);

}  // namespace parkstack::render
