#pragma once
// An RGBA image, top row first, and its PNG encoding (libpng).
#include <cstdint>
#include <string>
#include <vector>

namespace parkstack::render {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 at the top

  const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

/// Writes a PNG; throws std::runtime_error naming the file on failure.
void write_png(const Image& image, const std::string& file);

}  // namespace parkstack::render
