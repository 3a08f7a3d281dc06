#pragma once
// Where the scene's text and insets go, in pixels (x right, y down). Laid out
// once per renderer so nothing jumps between video frames: the title and HUD
// top left with the verdict banner under them, the scale bar bottom left, then
// the legend, the zoom inset and the overview inset each in the free corner
// that covers the least of the drawn scene. No two overlap; one that does not
// fit (or would cover too much of a small image) is left out.
#include <optional>
#include <string>
#include <vector>

#include "parkstack/render/palette.hpp"

namespace parkstack::render {

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool overlaps(const PixelRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool inside(int image_width, int image_height) const {
    return x0 >= 0 && y0 >= 0 && x1 <= image_width && y1 <= image_height && x0 < x1 && y0 < y1;
  }
};

/// 1 at 1280x720; text sizes and line widths scale with it (0.5 to 3).
double ui_scale(int width_px, int height_px);

/// A legend larger than this share of the image is left out (a thumbnail shows the scene, not a key).
inline constexpr double kMaxLegendShare = 0.12;

struct Overlays {
  double ui_scale = 1.0;
  PixelRect hud;                      // reserved for the title and the HUD lines, with a backdrop
  std::optional<PixelRect> banner;    // PASS / FAIL, under the HUD
  PixelRect scale_bar;
  std::optional<PixelRect> legend;    // with an opaque backdrop
  std::optional<PixelRect> zoom;      // the cusps, drawn larger, where they lie a few pixels apart
  std::optional<PixelRect> overview;  // the whole scene, where the camera frames part of it
  std::vector<Layer> legend_layers;   // what the legend lists: the layers drawn
};

}  // namespace parkstack::render
