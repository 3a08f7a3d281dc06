#pragma once
// An RGBA image, top row first, and its PNG encoding (libpng).
#include <cstdint>
#include <string>
#include <vector>

namespace parkstack::render {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

/// Every write goes through a clipping call (blend, fill_rect): drawing may
/// reach past the edges at any image size, the buffer never is.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 at the top

  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  /// The pixel's RGBA bytes; (x, y) must be inside (contains()).
  const std::uint8_t* pixel(int x, int y) const { return &rgba[offset(x, y)]; }
  /// Mixes the colour in with `coverage` in [0, 1] (times its alpha); outside the image, nothing.
  void blend(int x, int y, const Rgba& colour, float coverage);
  /// Fills the rectangle [x0, x1) x [y0, y1), clipped to the image.
  void fill_rect(int x0, int y0, int x1, int y1, const Rgba& colour);

 private:
  std::size_t offset(int x, int y) const;
};

/// Writes a PNG; throws std::runtime_error naming the file on failure.
void write_png(const Image& image, const std::string& file);

}  // namespace parkstack::render
