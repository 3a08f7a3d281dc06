#include "parkstack/render/text.hpp"

#include <algorithm>
#include <stdexcept>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "parkstack/core/error.hpp"

namespace parkstack::render {

struct TextRenderer::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
};

TextRenderer::TextRenderer(int pixel_size, const std::string& font_file) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->library)) throw core::EnvironmentError("FreeType: cannot initialise");
  if (FT_New_Face(impl_->library, font_file.c_str(), 0, &impl_->face))
    throw core::EnvironmentError(font_file + ": cannot load the font (is fonts-dejavu-core installed?)");
  FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(pixel_size));
}

TextRenderer::~TextRenderer() {
  if (impl_->face) FT_Done_Face(impl_->face);
  if (impl_->library) FT_Done_FreeType(impl_->library);
}

int TextRenderer::line_height() const { return static_cast<int>(impl_->face->size->metrics.height >> 6); }

int TextRenderer::width(const std::string& text) const {
  int w = 0;
  for (unsigned char ch : text)
    if (!FT_Load_Char(impl_->face, ch, FT_LOAD_DEFAULT)) w += static_cast<int>(impl_->face->glyph->advance.x >> 6);
  return w;
}

void TextRenderer::draw(Image& image, int x, int y, const std::string& text, const Rgba& c) const {
  int pen = x;
  for (unsigned char ch : text) {
    if (FT_Load_Char(impl_->face, ch, FT_LOAD_RENDER)) continue;
    const FT_GlyphSlot g = impl_->face->glyph;
    const FT_Bitmap& bm = g->bitmap;
    for (unsigned row = 0; row < bm.rows; ++row)
      for (unsigned col = 0; col < bm.width; ++col) {
        const int px = pen + g->bitmap_left + static_cast<int>(col);
        const int py = y - g->bitmap_top + static_cast<int>(row);
        image.blend(px, py, c, bm.buffer[row * static_cast<unsigned>(bm.pitch) + col] / 255.0f);  // clipped
      }
    pen += static_cast<int>(g->advance.x >> 6);
  }
}

}  // namespace parkstack::render
