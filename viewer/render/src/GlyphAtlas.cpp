#include "GlyphAtlas.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <system_error>

namespace hes::render {
namespace {

// FreeType's own messages; the library is built without FT_Error_String.
const char* freetypeMessage(FT_Error error) {
#undef FTERRORS_H_
#define FT_ERROR_START_LIST switch (error) {
#define FT_ERRORDEF(e, v, s) \
  case v:                    \
    return s;
#define FT_ERROR_END_LIST }
#include FT_ERRORS_H
  return "unknown FreeType error";
}

struct LibraryDeleter {
  void operator()(FT_Library library) const { FT_Done_FreeType(library); }
};
struct FaceDeleter {
  void operator()(FT_Face face) const { FT_Done_Face(face); }
};
using LibraryPtr = std::unique_ptr<std::remove_pointer_t<FT_Library>, LibraryDeleter>;
using FacePtr = std::unique_ptr<std::remove_pointer_t<FT_Face>, FaceDeleter>;

struct Bitmap {
  int width = 0;
  int rows = 0;
  std::vector<std::uint8_t> coverage;
};

constexpr int kMinPixelSize = 4;
constexpr int kMaxPixelSize = 256;
constexpr int kColumns = 16;
constexpr int kGap = 1;  // empty texels between cells, so that no glyph samples its neighbour

}  // namespace

const Glyph& GlyphAtlas::glyph(char c) const {
  return glyphs_[std::size_t(c - kFirst)];
}

std::variant<GlyphAtlas, std::string> GlyphAtlas::rasterize(const std::string& fontFile,
                                                            int pixelSize) {
  const std::string what = "font '" + fontFile + "'";
  if (pixelSize < kMinPixelSize || pixelSize > kMaxPixelSize)
    return what + ": a pixel size of " + std::to_string(pixelSize) + " is not possible (" +
           std::to_string(kMinPixelSize) + " to " + std::to_string(kMaxPixelSize) + ")";
  std::error_code ec;
  if (fontFile.empty()) return std::string("no font file named");
  if (!std::filesystem::is_regular_file(fontFile, ec))
    return what + ": " + (std::filesystem::exists(fontFile, ec) ? "not a file" : "no such file");

  FT_Library rawLibrary = nullptr;
  if (FT_Error e = FT_Init_FreeType(&rawLibrary))
    return std::string("FreeType does not start: ") + freetypeMessage(e);
  LibraryPtr library(rawLibrary);
  FT_Face rawFace = nullptr;
  if (FT_Error e = FT_New_Face(library.get(), fontFile.c_str(), 0, &rawFace))
    return what + " does not load: " + freetypeMessage(e);
  FacePtr face(rawFace);
  if (FT_Error e = FT_Set_Pixel_Sizes(face.get(), 0, FT_UInt(pixelSize)))
    return what + " has no size of " + std::to_string(pixelSize) + " pixels: " + freetypeMessage(e);
  if (FT_Get_Char_Index(face.get(), 'A') == 0) return what + " has no Latin letters";

  GlyphAtlas atlas;
  std::array<Bitmap, kLast - kFirst + 1> bitmaps;
  int maxTop = int(face->size->metrics.ascender >> 6);
  int maxBelow = int(-(face->size->metrics.descender >> 6));
  int minLeft = 0;
  glm::ivec2 cell(1);
  for (char c = kFirst; c <= kLast; ++c) {
    const std::size_t i = std::size_t(c - kFirst);
    if (FT_Error e = FT_Load_Char(face.get(), FT_ULong(c), FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT))
      return what + ": character '" + std::string(1, c) +
             "' does not render: " + freetypeMessage(e);
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& b = slot->bitmap;
    if (b.pixel_mode != FT_PIXEL_MODE_GRAY && b.width > 0)
      return what + ": FreeType gave no grey-level bitmap for '" + std::string(1, c) + "'";
    Glyph& g = atlas.glyphs_[i];
    g.size = {int(b.width), int(b.rows)};
    g.bearing = {slot->bitmap_left, slot->bitmap_top};
    g.advance = int(slot->advance.x >> 6);
    Bitmap& copy = bitmaps[i];
    copy.width = g.size.x;
    copy.rows = g.size.y;
    copy.coverage.resize(std::size_t(copy.width) * std::size_t(copy.rows));
    // A negative pitch means the buffer starts with the bottom row.
    const std::ptrdiff_t pitch = std::abs(b.pitch);
    for (int y = 0; y < copy.rows; ++y) {
      const int source = b.pitch >= 0 ? y : copy.rows - 1 - y;
      std::copy_n(b.buffer + source * pitch, copy.width,
                  copy.coverage.begin() + std::ptrdiff_t(y) * copy.width);
    }
    if (g.size.x > 0 && g.size.y > 0) {
      maxTop = std::max(maxTop, g.bearing.y);
      maxBelow = std::max(maxBelow, g.size.y - g.bearing.y);
      minLeft = std::min(minLeft, g.bearing.x);
    }
    cell = glm::max(cell, g.size);
  }
  atlas.ascent_ = maxTop;
  atlas.lineHeight_ = std::max(int(face->size->metrics.height >> 6), maxTop + maxBelow);
  atlas.inset_ = -minLeft;

  // A grid of equal cells, and one more cell that is solid for rectangles.
  const int count = int(bitmaps.size()) + 1;
  const glm::ivec2 pitch = cell + kGap;
  const int rows = (count + kColumns - 1) / kColumns;
  atlas.width_ = kColumns * pitch.x + kGap;
  atlas.height_ = rows * pitch.y + kGap;
  atlas.pixels_.assign(std::size_t(atlas.width_) * std::size_t(atlas.height_), 0);
  auto cellCorner = [&](int index) {
    return glm::ivec2(kGap + (index % kColumns) * pitch.x, kGap + (index / kColumns) * pitch.y);
  };
  for (std::size_t i = 0; i < bitmaps.size(); ++i) {
    const glm::ivec2 corner = cellCorner(int(i));
    atlas.glyphs_[i].atlasPosition = corner;
    const Bitmap& b = bitmaps[i];
    for (int y = 0; y < b.rows; ++y)
      std::copy_n(b.coverage.begin() + std::ptrdiff_t(y) * b.width, b.width,
                  atlas.pixels_.begin() + std::ptrdiff_t(corner.y + y) * atlas.width_ + corner.x);
  }
  const glm::ivec2 solid = cellCorner(count - 1);
  for (int y = 0; y < cell.y; ++y)
    std::fill_n(atlas.pixels_.begin() + std::ptrdiff_t(solid.y + y) * atlas.width_ + solid.x,
                cell.x, std::uint8_t(255));
  atlas.solidTexel_ = solid + cell / 2;
  return atlas;
}

}  // namespace hes::render
