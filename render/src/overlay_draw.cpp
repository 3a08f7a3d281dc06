#include "overlay_draw.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parkstack::render {

double ui_scale(int w, int h) { return std::clamp(std::min(w / 1280.0, h / 720.0), 0.5, 3.0); }

std::string fit_text(const TextRenderer& text, const std::string& s, int max_w) {
  if (text.width(s) <= max_w) return s;
  std::string cut = s;
  while (!cut.empty() && text.width(cut + "...") > max_w) cut.pop_back();
  return cut.empty() ? "" : cut + "...";
}

std::vector<std::string> wrap_items(const TextRenderer& text, const std::vector<std::string>& items, int max_w,
                                    int max_lines) {
  std::vector<std::string> lines;
  for (const auto& item : items) {
    if (!lines.empty() && text.width(lines.back() + "   " + item) <= max_w) {
      lines.back() += "   " + item;
    } else if (static_cast<int>(lines.size()) < max_lines) {
      lines.push_back(fit_text(text, item, max_w));
    }
  }
  return lines;
}

long ink(const Image& image, const PixelRect& r) {
  const auto bg = [](float c) { return static_cast<int>(std::lround(255.0f * c)); };
  const int br = bg(kBackground.r), bgc = bg(kBackground.g), bb = bg(kBackground.b);
  long count = 0;
  for (int y = std::max(r.y0, 0); y < std::min(r.y1, image.height); y += 2)
    for (int x = std::max(r.x0, 0); x < std::min(r.x1, image.width); x += 2) {
      const std::uint8_t* p = image.pixel(x, y);
      if (std::abs(p[0] - br) + std::abs(p[1] - bgc) + std::abs(p[2] - bb) <= 24) continue;
      // Light pixels (the tree, grid lines, translucent fills) matter less than lines and obstacles.
      count += p[0] + p[1] + p[2] > 3 * 190 ? 1 : 8;
    }
  return count;
}

std::vector<PixelRect> corners(int w, int h, int rw, int rh, int pad) {
  return {{w - pad - rw, pad, w - pad, pad + rh},
          {w - pad - rw, h - pad - rh, w - pad, h - pad},
          {pad, h - pad - rh, pad + rw, h - pad},
          {pad, pad, pad + rw, pad + rh}};
}

std::optional<PixelRect> least_covering(const Image& scene, const std::vector<PixelRect>& candidates,
                                        const std::vector<PixelRect>& taken) {
  std::optional<PixelRect> best;
  long best_ink = std::numeric_limits<long>::max();
  for (const auto& c : candidates) {
    if (!c.inside(scene.width, scene.height)) continue;
    if (std::any_of(taken.begin(), taken.end(), [&](const PixelRect& t) { return t.overlaps(c); })) continue;
    const long covered = ink(scene, c);
    if (covered < best_ink) best = c, best_ink = covered;
  }
  return best;
}

void draw_backdrop(Image& image, const PixelRect& r, float alpha) {
  image.fill_rect(r.x0, r.y0, r.x1, r.y1, {1.0f, 1.0f, 1.0f, alpha});
  const Rgba border = with_alpha(kInk, 0.35f);
  image.fill_rect(r.x0, r.y0, r.x1, r.y0 + 1, border);
  image.fill_rect(r.x0, r.y1 - 1, r.x1, r.y1, border);
  image.fill_rect(r.x0, r.y0, r.x0 + 1, r.y1, border);
  image.fill_rect(r.x1 - 1, r.y0, r.x1, r.y1, border);
}

void draw_lines(Image& image, const TextRenderer& text, const PixelRect& r, int pad, const std::vector<std::string>& lines) {
  int baseline = r.y0 + pad + text.line_height() * 3 / 4;
  for (const auto& line : lines) {
    text.draw(image, r.x0 + pad, baseline, line, kInk);
    baseline += text.line_height();
  }
}

void draw_banner(Image& image, const TextRenderer& big, const PixelRect& r, bool pass) {
  const Rgba fill = pass ? colour_of(Layer::goal) : Rgba{0.8f, 0.1f, 0.1f, 1.0f};
  image.fill_rect(r.x0, r.y0, r.x1, r.y1, fill);
  const std::string word = pass ? "PASS" : "FAIL";
  big.draw(image, r.x0 + (r.width() - big.width(word)) / 2, r.y0 + r.height() * 3 / 4, word, {1, 1, 1, 1});
}

namespace {
int swatch_width(const TextRenderer& text) { return text.line_height() * 3 / 2; }
}  // namespace

int legend_width(const TextRenderer& text, int pad, const std::vector<Layer>& layers) {
  int w = 0;
  for (Layer l : layers) w = std::max(w, text.width(std::string(style_of(l).legend)));
  return 3 * pad + swatch_width(text) + w;
}

void draw_legend(Image& image, const TextRenderer& text, const PixelRect& r, int pad, const std::vector<Layer>& layers) {
  draw_backdrop(image, r, 0.94f);
  const int lh = text.line_height(), sw = swatch_width(text);
  int top = r.y0 + pad;
  for (Layer l : layers) {
    const Rgba c = colour_of(l);
    const int x0 = r.x0 + pad, mid = top + lh / 2;
    const bool marker = l == Layer::cusp || l == Layer::lookahead, area = l == Layer::obstacle || l == Layer::tree;
    if (marker) {  // a dot ringed in ink, as drawn
      const int rad = std::max(3, lh / 4);
      image.fill_rect(x0 + sw / 2 - rad - 1, mid - rad - 1, x0 + sw / 2 + rad + 1, mid + rad + 1, kInk);
      image.fill_rect(x0 + sw / 2 - rad, mid - rad, x0 + sw / 2 + rad, mid + rad, c);
    } else if (area) {
      image.fill_rect(x0, mid - lh / 4, x0 + sw, mid + lh / 4, c);
    } else {  // a line
      const int half = std::max(1, lh / 8);
      image.fill_rect(x0, mid - half, x0 + sw, mid + half + 1, c);
    }
    text.draw(image, x0 + sw + pad, top + lh * 3 / 4, std::string(style_of(l).legend), kInk);
    top += lh;
  }
}

void draw_scale_bar(Image& image, const TextRenderer& text, const PixelRect& r, int bar_px, const std::string& label,
                    double ui) {
  draw_backdrop(image, r, 0.8f);
  const int t = std::max(2, static_cast<int>(std::lround(3 * ui)));
  const int x0 = r.x0 + t * 2, y = r.y1 - t * 3;
  image.fill_rect(x0, y - t / 2, x0 + bar_px, y + t - t / 2, kInk);
  image.fill_rect(x0, y - 3 * t, x0 + std::max(1, t / 2), y + t, kInk);
  image.fill_rect(x0 + bar_px - std::max(1, t / 2), y - 3 * t, x0 + bar_px, y + t, kInk);
  text.draw(image, x0 + bar_px + 2 * t, y + t, label, kInk);
}

double round_metres(double px_per_m, double want_px) {
  const double want = want_px / px_per_m;
  double best = 0.01;
  for (double base = 0.01; base < 1e5; base *= 10.0)
    for (double k : {1.0, 2.0, 5.0})
      if (k * base <= want) best = k * base;
  return best;
}

}  // namespace parkstack::render
