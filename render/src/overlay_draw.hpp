#pragma once
// The pieces of the overlay layout and the 2D drawing on the read-back image:
// backdrops, the HUD, the banner, the legend, the scale bar, grid labels.
#include <string>
#include <vector>

#include "parkstack/render/image.hpp"
#include "parkstack/render/overlay.hpp"
#include "parkstack/render/palette.hpp"
#include "parkstack/render/text.hpp"

namespace parkstack::render {

/// The items packed into lines no wider than max_width_px, " · " between
/// items; at most max_lines (items that do not fit are left out, in order).
std::vector<std::string> wrap_items(const TextRenderer& text, const std::vector<std::string>& items, int max_width_px,
                                    int max_lines);
/// The text cut (with "...") to max_width_px.
std::string fit_text(const TextRenderer& text, const std::string& s, int max_width_px);

/// How much of the drawn scene the rectangle would cover: sampled pixels that are not the
/// background, dark ones weighing more than light ones.
long ink(const Image& image, const PixelRect& rect);

/// The four corner rectangles of the given size, `pad` from the edges: top right, bottom right,
/// bottom left, top left.
std::vector<PixelRect> corners(int width, int height, int rect_width, int rect_height, int pad);

/// The free corner (not overlapping `taken`, inside the image) covering the least ink; none when all are taken.
std::optional<PixelRect> least_covering(const Image& scene, const std::vector<PixelRect>& candidates,
                                        const std::vector<PixelRect>& taken);

void draw_backdrop(Image& image, const PixelRect& rect, float alpha);
void draw_lines(Image& image, const TextRenderer& text, const PixelRect& rect, int pad, const std::vector<std::string>& lines);
void draw_banner(Image& image, const TextRenderer& big, const PixelRect& rect, bool pass);
/// One row per layer: its swatch and its name.
void draw_legend(Image& image, const TextRenderer& text, const PixelRect& rect, int pad, const std::vector<Layer>& layers);
int legend_width(const TextRenderer& text, int pad, const std::vector<Layer>& layers);
void draw_scale_bar(Image& image, const TextRenderer& text, const PixelRect& rect, int bar_px, const std::string& label,
                    double ui);

/// A round number of metres that spans about `want_px` pixels.
double round_metres(double px_per_m, double want_px);

}  // namespace parkstack::render
