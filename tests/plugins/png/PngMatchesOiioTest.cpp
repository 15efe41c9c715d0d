// The png plugin replaces OpenImageIO for .png: for every layout a PNG can store it must give
// the pixels, channels and type that the image plugin (hes_image_objects) gives for the file.

#include <gtest/gtest.h>
#include <png.h>

#include <filesystem>

#include "ImageFileReader.h"
#include "ImageFileWriter.h"
#include "PngReader.h"
#include "PngTestFiles.h"
#include "hes_test/TestEnvironment.h"

namespace fs = std::filesystem;
using png_test::RawPng;

namespace {

struct Layout {
  const char* name;
  int colorType;
  int bitDepth;
  int samples;       // per pixel as stored
  int channels;      // after expansion
  bool transparent;  // with a tRNS chunk
  bool interlaced;
};

RawPng make(const Layout& l, unsigned seed) {
  // Odd sizes, so that the partial bytes of packed rows and the Adam7 passes' edges are used.
  RawPng raw = png_test::randomRaw(13, 11, l.bitDepth, l.colorType, l.samples, seed);
  raw.interlaced = l.interlaced;
  if (l.colorType == PNG_COLOR_TYPE_PALETTE) {
    const int entries = 1 << std::min(l.bitDepth, 8);
    for (int i = 0; i < entries * 3; ++i)
      raw.palette.push_back(std::uint8_t(i * 37 + 5));
    if (l.transparent)  // shorter than the palette: the rest are opaque
      for (int i = 0; i < std::max(1, entries / 2); ++i)
        raw.paletteAlpha.push_back(std::uint8_t(i * 50));
  } else if (l.transparent && (l.colorType == PNG_COLOR_TYPE_GRAY)) {
    raw.transparentGrey = 1;
  } else if (l.transparent) {
    raw.transparentRgb = true;
  }
  return raw;
}

sg::ref_ptr<sg::Image> readBoth(const fs::path& file, sg::ref_ptr<sg::Image>& oiio) {
  sg::ImageResult ours = hes::png::readPngFile(file, {});
  EXPECT_TRUE(ours.ok()) << ours.message();
  sg::ImageResult theirs = hes::image::readImageFile(file, {});
  EXPECT_TRUE(theirs.ok()) << theirs.message();
  oiio = theirs.object();
  return ours.object();
}

}  // namespace

TEST(PngMatchesOiio, EveryStoredLayout) {
  const Layout layouts[] = {
      {"grey1", PNG_COLOR_TYPE_GRAY, 1, 1, 1, false, false},
      {"grey2", PNG_COLOR_TYPE_GRAY, 2, 1, 1, false, false},
      {"grey4", PNG_COLOR_TYPE_GRAY, 4, 1, 1, false, false},
      {"grey8", PNG_COLOR_TYPE_GRAY, 8, 1, 1, false, false},
      {"grey16", PNG_COLOR_TYPE_GRAY, 16, 1, 1, false, false},
      {"grey2-trns", PNG_COLOR_TYPE_GRAY, 2, 1, 2, true, false},
      {"grey8-trns", PNG_COLOR_TYPE_GRAY, 8, 1, 2, true, false},
      {"grey16-trns", PNG_COLOR_TYPE_GRAY, 16, 1, 2, true, false},
      {"greyalpha8", PNG_COLOR_TYPE_GRAY_ALPHA, 8, 2, 2, false, false},
      {"greyalpha16", PNG_COLOR_TYPE_GRAY_ALPHA, 16, 2, 2, false, false},
      {"rgb8", PNG_COLOR_TYPE_RGB, 8, 3, 3, false, false},
      {"rgb16", PNG_COLOR_TYPE_RGB, 16, 3, 3, false, false},
      {"rgb8-trns", PNG_COLOR_TYPE_RGB, 8, 3, 4, true, false},
      {"rgb16-trns", PNG_COLOR_TYPE_RGB, 16, 3, 4, true, false},
      {"rgba8", PNG_COLOR_TYPE_RGB_ALPHA, 8, 4, 4, false, false},
      {"rgba16", PNG_COLOR_TYPE_RGB_ALPHA, 16, 4, 4, false, false},
      {"palette1", PNG_COLOR_TYPE_PALETTE, 1, 1, 3, false, false},
      {"palette2", PNG_COLOR_TYPE_PALETTE, 2, 1, 3, false, false},
      {"palette4", PNG_COLOR_TYPE_PALETTE, 4, 1, 3, false, false},
      {"palette8", PNG_COLOR_TYPE_PALETTE, 8, 1, 3, false, false},
      {"palette4-trns", PNG_COLOR_TYPE_PALETTE, 4, 1, 4, true, false},
      {"palette8-trns", PNG_COLOR_TYPE_PALETTE, 8, 1, 4, true, false},
      {"adam7-rgb8", PNG_COLOR_TYPE_RGB, 8, 3, 3, false, true},
      {"adam7-grey16", PNG_COLOR_TYPE_GRAY, 16, 1, 1, false, true},
      {"adam7-greyalpha8", PNG_COLOR_TYPE_GRAY_ALPHA, 8, 2, 2, false, true},
      {"adam7-palette2", PNG_COLOR_TYPE_PALETTE, 2, 1, 3, false, true},
      {"adam7-rgba16", PNG_COLOR_TYPE_RGB_ALPHA, 16, 4, 4, false, true},
  };
  hes_test::TempDir dir;
  unsigned seed = 1;
  for (const Layout& l : layouts) {
    SCOPED_TRACE(l.name);
    const fs::path file = dir / (std::string(l.name) + ".png");
    hes_test::writeText(file, png_test::encodeRaw(make(l, seed++)));
    sg::ref_ptr<sg::Image> oiio;
    sg::ref_ptr<sg::Image> ours = readBoth(file, oiio);
    ASSERT_TRUE(ours && oiio);
    EXPECT_EQ(ours->width, 13);
    EXPECT_EQ(ours->height, 11);
    EXPECT_EQ(ours->channels, l.channels);
    EXPECT_EQ(ours->pixelType, l.bitDepth == 16 ? sg::PixelType::UInt16 : sg::PixelType::UInt8);
    EXPECT_EQ(ours->fileName, file.string());
    EXPECT_EQ(png_test::differences(*ours, *oiio), "");
  }
}

// Values checked by hand too, so that both readers cannot agree on a wrong answer.
TEST(PngMatchesOiio, KnownValues) {
  hes_test::TempDir dir;
  RawPng palette;
  palette.width = 3;
  palette.height = 2;
  palette.bitDepth = 1;
  palette.colorType = PNG_COLOR_TYPE_PALETTE;
  palette.palette = {10, 20, 30, 200, 100, 50};
  palette.paletteAlpha = {7};                   // entry 0 is nearly transparent, entry 1 opaque
  palette.rows = {{0b01000000}, {0b10100000}};  // top row: 0 1 0; bottom row: 1 0 1
  hes_test::writeText(dir / "p.png", png_test::encodeRaw(palette));
  sg::ImageResult r = hes::png::readPngFile(dir / "p.png", {});
  ASSERT_TRUE(r.ok()) << r.message();
  const sg::Image& p = *r.object();
  ASSERT_EQ(p.channels, 4);
  const std::vector<std::uint8_t> expected = {10, 20, 30, 7, 200, 100, 50, 255,
                                              10, 20, 30, 7, 200, 100, 50, 255,
                                              10, 20, 30, 7, 200, 100, 50, 255};
  EXPECT_EQ(p.data, expected);

  RawPng grey16;
  grey16.width = 2;
  grey16.height = 1;
  grey16.bitDepth = 16;
  grey16.colorType = PNG_COLOR_TYPE_GRAY;
  grey16.rows = {{0x12, 0x34, 0xfe, 0x01}};  // big-endian in the file
  hes_test::writeText(dir / "g.png", png_test::encodeRaw(grey16));
  r = hes::png::readPngFile(dir / "g.png", {});
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r.object()->pixel<std::uint16_t>(0, 0)[0], 0x1234);
  EXPECT_EQ(r.object()->pixel<std::uint16_t>(1, 0)[0], 0xfe01);
}

// What the image plugin wrote before this plugin existed (the pipeline's textures until now)
// reads the same through both.
TEST(PngMatchesOiio, FilesOpenImageIoWrote) {
  hes_test::TempDir dir;
  for (int channels = 1; channels <= 4; ++channels)
    for (sg::PixelType type : {sg::PixelType::UInt8, sg::PixelType::UInt16}) {
      SCOPED_TRACE(std::to_string(channels) + (type == sg::PixelType::UInt8 ? " x 8" : " x 16"));
      const fs::path file = dir / "oiio.png";
      auto original = png_test::gradient(41, 17, channels, type);
      ASSERT_TRUE(hes::image::writeImageFile(*original, file, {}).ok());
      sg::ref_ptr<sg::Image> oiio;
      sg::ref_ptr<sg::Image> ours = readBoth(file, oiio);
      ASSERT_TRUE(ours && oiio);
      EXPECT_EQ(png_test::differences(*ours, *oiio), "");
      EXPECT_EQ(png_test::differences(*ours, *original), "");
    }
}
