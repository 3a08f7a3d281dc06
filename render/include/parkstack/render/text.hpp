#pragma once
// Real text with FreeType (DejaVu Sans from Debian's fonts-dejavu-core),
// composited onto an image after it is read back from GL.
#include <memory>
#include <string>

#include "parkstack/render/image.hpp"

namespace parkstack::render {

inline constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

class TextRenderer {
 public:
  /// Throws std::runtime_error naming the font file when it cannot be loaded.
  explicit TextRenderer(int pixel_size, const std::string& font_file = kDefaultFont);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  /// Draws text with its baseline at y, starting at x (pixels, y down).
  void draw(Image& image, int x, int y, const std::string& text, const Rgba& colour) const;
  int width(const std::string& text) const;
  int line_height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace parkstack::render
