#include "parkstack/render/image.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace parkstack::render {

std::size_t Image::offset(int x, int y) const {
  if (!contains(x, y))
    throw std::out_of_range("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") outside a " +
                            std::to_string(width) + "x" + std::to_string(height) + " image");
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
}

void Image::blend(int x, int y, const Rgba& c, float coverage) {
  if (!contains(x, y)) return;
  const float a = std::clamp(coverage, 0.0f, 1.0f) * c.a;
  std::uint8_t* p = &rgba[offset(x, y)];
  const float rgb[3] = {c.r, c.g, c.b};
  for (int k = 0; k < 3; ++k)
    p[k] = static_cast<std::uint8_t>(std::clamp(p[k] * (1.0f - a) + 255.0f * rgb[k] * a, 0.0f, 255.0f));
}

void Image::fill_rect(int x0, int y0, int x1, int y1, const Rgba& c) {
  for (int y = std::max(y0, 0); y < std::min(y1, height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, width); ++x) blend(x, y, c, 1.0f);
}

}  // namespace parkstack::render
