#pragma once
// The colours of the scene's layers, one table that the drawing and the legend
// both read. Chromatic layers take the Okabe-Ito palette (Okabe & Ito 2008,
// "Color Universal Design"), which stays apart for the common colour-vision
// deficiencies; the rest are greys of distinct lightness. The render tests
// check every pair in CIELAB, as seen and under simulated deuteranopia,
// protanopia and tritanopia (Machado et al. 2009).
#include <array>
#include <string_view>

#include "parkstack/render/image.hpp"

namespace parkstack::render {

enum class Layer {
  obstacle,
  start,
  goal,
  tree,
  path_before_opt,
  path_forward,
  path_reverse,
  cusp,
  trace,
  car,
  lookahead,
  agent,
  agent_trail,
  seen,
  beam,
};

struct LayerStyle {
  Layer layer;
  std::string_view legend;  // its line in the legend
  Rgba colour;
};

namespace detail {
constexpr Rgba rgb(int r, int g, int b) {
  return {static_cast<float>(r) / 255.0f, static_cast<float>(g) / 255.0f, static_cast<float>(b) / 255.0f, 1.0f};
}
}  // namespace detail

/// In legend order.
inline constexpr std::array<LayerStyle, 15> kLayerStyles{{
    {Layer::obstacle, "obstacle", detail::rgb(125, 125, 125)},
    {Layer::start, "start pose", detail::rgb(55, 55, 55)},
    {Layer::goal, "goal pose", detail::rgb(0, 158, 115)},             // bluish green
    {Layer::tree, "tree grown", detail::rgb(205, 205, 205)},
    {Layer::path_before_opt, "path before optimisation", detail::rgb(230, 159, 0)},  // orange
    {Layer::path_forward, "path, forward", detail::rgb(0, 114, 178)},  // blue
    {Layer::path_reverse, "path, reverse", detail::rgb(204, 121, 167)},  // reddish purple
    {Layer::cusp, "cusp (gear change)", detail::rgb(240, 228, 66)},   // yellow
    {Layer::trace, "driven trace", detail::rgb(0, 0, 0)},
    {Layer::car, "car", detail::rgb(213, 94, 0)},                      // vermillion
    {Layer::lookahead, "lookahead point", detail::rgb(86, 180, 233)},  // sky blue
    {Layer::agent, "agent (moves; the planner never saw it)", detail::rgb(120, 28, 129)},  // dark purple
    {Layer::agent_trail, "agent's way so far", detail::rgb(170, 120, 180)},
    {Layer::seen, "what the sensors track", detail::rgb(220, 20, 60)},  // crimson
    {Layer::beam, "sensor rays (a dot where one hit)", detail::rgb(150, 230, 140)},  // light green
}};

inline constexpr Rgba kBackground = detail::rgb(247, 247, 242);
inline constexpr Rgba kInk = detail::rgb(25, 25, 25);  // text, scale bar, outlines

constexpr const LayerStyle& style_of(Layer layer) {
  for (const auto& s : kLayerStyles)
    if (s.layer == layer) return s;
  return kLayerStyles[0];  // unreachable: every layer has a row (a test checks)
}
constexpr Rgba colour_of(Layer layer) { return style_of(layer).colour; }
constexpr Rgba with_alpha(Rgba c, float a) { return {c.r, c.g, c.b, a}; }

}  // namespace parkstack::render
