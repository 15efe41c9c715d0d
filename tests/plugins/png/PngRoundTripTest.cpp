#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <variant>

#include "ImageFileReader.h"
#include "ImageFileWriter.h"
#include "PngReader.h"
#include "PngTestFiles.h"
#include "PngWriter.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"

namespace fs = std::filesystem;
using png_test::differences;
using png_test::gradient;

namespace {

sg::ref_ptr<sg::Image> writeAndRead(const sg::Image& image, const fs::path& file,
                                    const sg::Options& options = {}) {
  sg::WriteResult w = hes::png::writePngFile(image, file, options);
  EXPECT_TRUE(w.ok()) << w.message();
  sg::ImageResult r = hes::png::readPngFile(file, {});
  EXPECT_TRUE(r.ok()) << r.message();
  return r.object();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(PngRoundTrip, EveryPixelLayoutGivesBackTheSamePixels) {
  hes_test::TempDir dir;
  for (int channels = 1; channels <= 4; ++channels)
    for (sg::PixelType type : {sg::PixelType::UInt8, sg::PixelType::UInt16}) {
      const std::string name =
          std::to_string(channels) + (type == sg::PixelType::UInt8 ? "x8" : "x16") + ".png";
      SCOPED_TRACE(name);
      // Not square and odd-sized, so that swapped axes or row padding would show.
      auto original = gradient(37, 23, channels, type);
      auto back = writeAndRead(*original, dir / name);
      ASSERT_TRUE(back);
      EXPECT_EQ(differences(*original, *back), "");
      EXPECT_EQ(back->fileName, (dir / name).string());
      // OpenImageIO reads what this plugin writes, the same.
      sg::ImageResult oiio = hes::image::readImageFile(dir / name, {});
      ASSERT_TRUE(oiio.ok()) << oiio.message();
      EXPECT_EQ(differences(*original, *oiio.object()), "");
    }
}

TEST(PngRoundTrip, RowsAreTopFirst) {
  auto image = sg::Image::create(2, 2, 1, sg::PixelType::UInt8);
  image->data = {10, 20, 200, 250};  // top row dark, bottom row bright
  hes_test::TempDir dir;
  auto back = writeAndRead(*image, dir / "rows.png");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->data, image->data);
  // The image plugin's reader agrees on which row is the top.
  sg::ImageResult oiio = hes::image::readImageFile(dir / "rows.png", {});
  ASSERT_TRUE(oiio.ok()) << oiio.message();
  EXPECT_EQ(oiio.object()->data, image->data);
}

TEST(PngRoundTrip, FloatBecomesSixteenBitsClamped) {
  hes_test::TempDir dir;
  auto image = sg::Image::create(5, 1, 1, sg::PixelType::Float32);
  const float values[] = {0.0f, 0.5f, 2.0f, -1.0f, std::numeric_limits<float>::quiet_NaN()};
  std::memcpy(image->data.data(), values, sizeof(values));
  auto back = writeAndRead(*image, dir / "f.png");
  ASSERT_TRUE(back);
  ASSERT_EQ(back->pixelType, sg::PixelType::UInt16);
  EXPECT_EQ(back->pixel<std::uint16_t>(0, 0)[0], 0);
  EXPECT_NEAR(back->pixel<std::uint16_t>(1, 0)[0], 32768, 1);
  EXPECT_EQ(back->pixel<std::uint16_t>(2, 0)[0], 65535);
  EXPECT_EQ(back->pixel<std::uint16_t>(3, 0)[0], 0);
  EXPECT_EQ(back->pixel<std::uint16_t>(4, 0)[0], 0);
}

TEST(PngRoundTrip, EveryFilterAndLevelIsLossless) {
  auto original = gradient(64, 9, 3, sg::PixelType::UInt8);
  for (const char* filter : {"none", "sub", "up", "average", "paeth", "all"})
    for (const char* level : {"0", "1", "6", "9"}) {
      SCOPED_TRACE(std::string(filter) + " level " + level);
      sg::Options options;
      options.set("png.filter", filter);
      options.set("png.compressionLevel", level);
      auto encoded = hes::png::encodePng(*original, "mem.png", options);
      ASSERT_TRUE(std::holds_alternative<std::string>(encoded));
      sg::ImageResult r = hes::png::readPng(std::get<std::string>(encoded), "mem.png", {});
      ASSERT_TRUE(r.ok()) << r.message();
      EXPECT_EQ(differences(*original, *r.object()), "");
    }
  // Level 0 stores: bigger than level 9.
  sg::Options stored, best;
  stored.set("png.compressionLevel", "0");
  best.set("png.compressionLevel", "9");
  EXPECT_GT(std::get<std::string>(hes::png::encodePng(*original, "a", stored)).size(),
            std::get<std::string>(hes::png::encodePng(*original, "b", best)).size());
}

TEST(PngRoundTrip, RefusesWhatPngCannotHold) {
  hes_test::TempDir dir;
  sg::Image empty;
  sg::WriteResult w = hes::png::writePngFile(empty, dir / "empty.png", {});
  ASSERT_FALSE(w.ok());
  EXPECT_TRUE(contains(w.message(), "empty.png")) << w.message();
  EXPECT_TRUE(contains(w.message(), "empty image")) << w.message();
  sg::Image reference;  // a size without pixels: a reference by file name only
  reference.width = 4;
  reference.height = 4;
  reference.channels = 3;
  EXPECT_FALSE(hes::png::writePngFile(reference, dir / "ref.png", {}).ok());
  w = hes::png::writePngFile(*gradient(4, 4, 6, sg::PixelType::UInt8), dir / "six.png", {});
  ASSERT_FALSE(w.ok());
  EXPECT_TRUE(contains(w.message(), "6 channels")) << w.message();
  auto wrongSize = gradient(4, 4, 3, sg::PixelType::UInt8);
  wrongSize->data.pop_back();
  EXPECT_FALSE(hes::png::writePngFile(*wrongSize, dir / "short.png", {}).ok());
  sg::Options badFilter;
  badFilter.set("png.filter", "zigzag");
  w = hes::png::writePngFile(*gradient(4, 4, 3, sg::PixelType::UInt8), dir / "f.png", badFilter);
  ASSERT_FALSE(w.ok());
  EXPECT_TRUE(contains(w.message(), "zigzag")) << w.message();
  EXPECT_TRUE(fs::is_empty(dir.path())) << "a refused write left a file";
}

TEST(PngRoundTrip, UnwritablePathNamesTheFile) {
  hes_test::TempDir dir;
  const fs::path target = dir / "no-such-folder" / "out.png";
  sg::WriteResult w = hes::png::writePngFile(*gradient(4, 4, 3, sg::PixelType::UInt8), target, {});
  ASSERT_FALSE(w.ok());
  EXPECT_TRUE(contains(w.message(), target.string())) << w.message();
}

// The Registry hands .png to this plugin alone (the image plugin no longer names it), writes to
// a temporary twin and renames it.
TEST(PngRoundTrip, ThroughTheRegistry) {
  sg::Registry registry;
  const auto handlers = registry.readerWritersFor("png");
  ASSERT_EQ(handlers.size(), 1u);
  EXPECT_EQ(handlers[0].first, "png");
  hes_test::TempDir dir;
  auto original = gradient(20, 10, 4, sg::PixelType::UInt16);
  sg::WriteResult w = registry.writeImage(*original, dir / "out.PNG");
  ASSERT_TRUE(w.ok()) << w.message();
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path()))
    names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"out.PNG"});
  EXPECT_EQ(hes_test::readText(dir / "out.PNG").substr(0, 8), png_test::signature());
  sg::ImageResult r = registry.readImage(dir / "out.PNG");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(differences(*original, *r.object()), "");
  // Other formats still go to OpenImageIO.
  const auto tiff = registry.readerWritersFor("tif");
  ASSERT_EQ(tiff.size(), 1u);
  EXPECT_EQ(tiff[0].first, "image");
}

TEST(PngRoundTrip, HesConvBetweenPngAndTiff) {
  hes_test::TempDir dir;
  auto original = gradient(30, 20, 4, sg::PixelType::UInt8);
  ASSERT_TRUE(hes::png::writePngFile(*original, dir / "a.png", {}).ok());
  const std::string conv = (hes_test::binDir() / "hes-conv").string();
  auto c = hes_test::run(conv, {(dir / "a.png").string(), (dir / "b.tif").string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  EXPECT_TRUE(contains(c.out, "30x20")) << c.out;
  c = hes_test::run(conv, {(dir / "b.tif").string(), (dir / "c.png").string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  sg::ImageResult r = hes::png::readPngFile(dir / "c.png", {});
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(differences(*original, *r.object()), "");
  // hes-conv --formats lists .png once, under the png plugin.
  c = hes_test::run(conv, {"--formats"});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  const std::size_t first = c.out.find("  .png ");
  ASSERT_NE(first, std::string::npos) << c.out;
  EXPECT_EQ(c.out.find("  .png ", first + 1), std::string::npos) << c.out;
  EXPECT_TRUE(contains(c.out, "png (reader/writer): PNG images through libpng")) << c.out;
}
