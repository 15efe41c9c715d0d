#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hes::render {

// One rasterized character: where it lies in the atlas and where it goes relative to the pen on
// the baseline (bearing.y is up from the baseline, as FreeType gives it).
struct Glyph {
  glm::ivec2 atlasPosition{0};
  glm::ivec2 size{0};
  glm::ivec2 bearing{0};
  int advance = 0;
};

// A glyph placed by layout(): its top-left corner in pixels (y down) relative to the text's
// top-left corner.
struct PlacedGlyph {
  const Glyph* glyph;
  glm::ivec2 topLeft;
};

// Printable ASCII of one font at one pixel size, rasterized by FreeType into a single 8-bit
// coverage image (row 0 on top), plus the line metrics that text layout needs. No GL here.
class GlyphAtlas {
 public:
  static constexpr char kFirst = ' ';
  static constexpr char kLast = '~';
  static constexpr int kTabColumns = 4;

  // The atlas, or why the font gives none (a missing file, not a font, no such pixel size).
  static std::variant<GlyphAtlas, std::string> rasterize(const std::string& fontFile,
                                                         int pixelSize);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  // A texel inside a fully covered block, for solid rectangles drawn with the same texture.
  glm::ivec2 solidTexel() const { return solidTexel_; }
  int lineHeight() const { return lineHeight_; }

  // Lays out `text` (lines split at '\n'; a tab goes to the next multiple of kTabColumns
  // spaces; any other character outside printable ASCII, and each UTF-8 sequence, shows as '?')
  // and calls emit(PlacedGlyph) for each glyph with ink. Returns the box that holds all of the
  // ink and all of the advances: every emitted glyph lies inside (0,0)-(size).
  template <typename Emit>
  glm::ivec2 layout(std::string_view text, Emit&& emit) const;

  glm::ivec2 measure(std::string_view text) const {
    return layout(text, [](const PlacedGlyph&) {});
  }

 private:
  GlyphAtlas() = default;
  const Glyph& glyph(char c) const;

  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> pixels_;
  std::array<Glyph, kLast - kFirst + 1> glyphs_{};
  glm::ivec2 solidTexel_{0};
  int ascent_ = 0;      // baseline below a line's top
  int lineHeight_ = 0;  // holds every glyph's ink: no line's ink reaches into the next
  int inset_ = 0;       // room for glyphs that reach left of the pen
};

template <typename Emit>
glm::ivec2 GlyphAtlas::layout(std::string_view text, Emit&& emit) const {
  const int tabWidth = glyph(' ').advance * kTabColumns;
  int right = 0;
  int lines = 1;
  int pen = inset_;
  int top = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char byte = static_cast<unsigned char>(text[i]);
    if (byte == '\n') {
      if (pen > inset_) right = std::max(right, pen);
      pen = inset_;
      top += lineHeight_;
      ++lines;
      continue;
    }
    if (byte == '\t') {
      const int column = pen - inset_;
      pen = inset_ + (tabWidth > 0 ? (column / tabWidth + 1) * tabWidth : column);
      continue;
    }
    if (byte == '\r' || (byte & 0xc0) == 0x80) continue;  // CR, UTF-8 continuation bytes
    const char c = (byte >= kFirst && byte <= kLast) ? char(byte) : '?';
    const Glyph& g = glyph(c);
    if (g.size.x > 0 && g.size.y > 0) {
      const glm::ivec2 corner(pen + g.bearing.x, top + ascent_ - g.bearing.y);
      emit(PlacedGlyph{&g, corner});
      right = std::max(right, corner.x + g.size.x);
    }
    pen += g.advance;
  }
  if (pen > inset_) right = std::max(right, pen);
  return {right, lines * lineHeight_};
}

}  // namespace hes::render
