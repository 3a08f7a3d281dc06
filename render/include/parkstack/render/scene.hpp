#pragma once
// The scene of a parking run, drawn from core types only: obstacles, start and
// goal, the planner's tree, the path before and after optimisation (by gear,
// cusps marked), the driven trace on top of it, the car (translucent, so the
// path under it shows), the lookahead point; then the title and HUD, a
// verdict banner, a legend of what is drawn, a metre scale bar, and insets
// (overlay.hpp). Colours come from palette.hpp; the camera frames the
// manoeuvre (framing.hpp) unless told otherwise.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "parkstack/core/path.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/render/canvas.hpp"
#include "parkstack/render/overlay.hpp"
#include "parkstack/render/palette.hpp"

namespace parkstack::render {

struct SceneLayers {
  std::vector<std::vector<core::Pose>> tree;
  core::Path path_before_opt;
  core::Path path;
  std::vector<core::Pose> trace;            // driven so far
  std::optional<core::Pose> car;            // where to draw the car
  double steer_rad = 0.0;                   // its front wheels' angle
  std::optional<Eigen::Vector2d> lookahead;
  // The moving world (a scenario with agents): each present agent's outline
  // and its way so far, and the points the car's sensors track.
  struct Agent {
    core::Obstacles outline;
    std::vector<Eigen::Vector2d> trail;
  };
  std::vector<Agent> agents;
  std::vector<Eigen::Vector2d> seen;
  // `run --show-sensors`: the rays of the sensors' latest firing, and where they hit.
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> beams;
  std::vector<Eigen::Vector2d> hits;
  std::vector<std::string> hud;             // items, packed into lines at the top left
  std::optional<bool> verdict;              // a PASS / FAIL banner under the HUD
  std::string title;
  // Read from the layers a renderer is made with (the plan's):
  bool grid = false;                        // a metric grid with its coordinates
  std::optional<core::Bounds> frame;        // what the camera shows; default: the manoeuvre
};

/// Renders many frames of one scenario and plan: the scenario, the plan's
/// layers, the camera and the layout are fixed by the first frame; each
/// frame adds the trace, the car, the lookahead point, the HUD and the
/// verdict of its own layers.
class SceneRenderer {
 public:
  SceneRenderer(GlContext& context, const core::Scenario& scenario, const SceneLayers& plan, int width = 1280,
                int height = 720);
  ~SceneRenderer();
  /// The frame; valid until the next render() (its storage is reused).
  const Image& render(const SceneLayers& frame);

  const Camera& camera() const;
  /// Where the overlays went; set by the first render().
  const Overlays& overlays() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The world rectangle the camera of these layers fits: layers.frame, else the manoeuvre.
core::Bounds scene_frame(const core::Scenario& scenario, const SceneLayers& layers);

/// Draws the scene at width x height pixels.
Image render_scene(GlContext& context, const core::Scenario& scenario, const SceneLayers& layers, int width = 1280,
                   int height = 720);

}  // namespace parkstack::render
