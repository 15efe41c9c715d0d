#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "ImageFileReader.h"
#include "ImageFileWriter.h"
#include "ImageReaderWriter.h"
#include "ImageTestPatterns.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"

namespace fs = std::filesystem;
using image_test::gradient;
using image_test::maxDifference;

namespace {

struct Case {
  const char* file;
  int channels;
  sg::PixelType type;
};

sg::ref_ptr<sg::Image> writeAndRead(const sg::Image& image, const fs::path& file) {
  sg::WriteResult w = hes::image::writeImageFile(image, file, {});
  EXPECT_TRUE(w.ok()) << w.message();
  sg::ImageResult r = hes::image::readImageFile(file, {});
  EXPECT_TRUE(r.ok()) << r.message();
  return r.object();
}

}  // namespace

TEST(ImageRoundTrip, LosslessFormatsGiveBackTheSamePixels) {
  const Case cases[] = {
      {"rgb8.png", 3, sg::PixelType::UInt8},     {"rgba8.png", 4, sg::PixelType::UInt8},
      {"grey8.png", 1, sg::PixelType::UInt8},    {"rgb16.png", 3, sg::PixelType::UInt16},
      {"grey16.png", 1, sg::PixelType::UInt16},  {"rgb8.tif", 3, sg::PixelType::UInt8},
      {"rgba16.tiff", 4, sg::PixelType::UInt16}, {"float.tif", 3, sg::PixelType::Float32},
      {"float.exr", 3, sg::PixelType::Float32},  {"rgbaf.exr", 4, sg::PixelType::Float32},
      {"greyf.exr", 1, sg::PixelType::Float32},
  };
  hes_test::TempDir dir;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    // Not square and odd-sized, so that swapped axes or row padding would show.
    auto original = gradient(37, 23, c.channels, c.type);
    auto back = writeAndRead(*original, dir / c.file);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->width, 37);
    EXPECT_EQ(back->height, 23);
    EXPECT_EQ(back->channels, c.channels);
    EXPECT_EQ(back->pixelType, c.type);
    EXPECT_EQ(back->fileName, (dir / c.file).string());
    EXPECT_EQ(maxDifference(*original, *back), 0.0);
  }
}

TEST(ImageRoundTrip, RowsAreTopFirst) {
  auto image = sg::Image::create(2, 2, 1, sg::PixelType::UInt8);
  image->data = {10, 20, 200, 250};  // top row dark, bottom row bright
  hes_test::TempDir dir;
  auto back = writeAndRead(*image, dir / "rows.png");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->data, image->data);
}

TEST(ImageRoundTrip, JpegIsClose) {
  hes_test::TempDir dir;
  auto original = gradient(64, 40, 3, sg::PixelType::UInt8);
  auto back = writeAndRead(*original, dir / "photo.jpg");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->pixelType, sg::PixelType::UInt8);
  EXPECT_EQ(back->channels, 3);
  EXPECT_LE(maxDifference(*original, *back), 12.0);
  // A smooth gradient compresses well: most pixels are within a level or two.
  double sum = 0.0;
  for (std::size_t i = 0; i < back->data.size(); ++i)
    sum += std::abs(int(back->data[i]) - int(original->data[i]));
  EXPECT_LT(sum / double(back->data.size()), 2.0);
}

TEST(ImageRoundTrip, FloatToJpegBecomesEightBits) {
  hes_test::TempDir dir;
  auto image = sg::Image::create(16, 8, 3, sg::PixelType::Float32);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x)
      for (int c = 0; c < 3; ++c)
        image->pixel<float>(x, y)[c] = float(x) / 15.0f;
  auto back = writeAndRead(*image, dir / "float.jpeg");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->pixelType, sg::PixelType::UInt8);
  EXPECT_NEAR(back->pixel<std::uint8_t>(0, 4)[0], 0, 6);
  EXPECT_NEAR(back->pixel<std::uint8_t>(15, 4)[1], 255, 6);
  EXPECT_NEAR(back->pixel<std::uint8_t>(8, 4)[2], 136, 8);
}

TEST(ImageRoundTrip, FloatToPngKeepsSixteenBits) {
  hes_test::TempDir dir;
  auto image = sg::Image::create(3, 1, 1, sg::PixelType::Float32);
  const float values[] = {0.0f, 0.5f, 2.0f};  // 2 clamps to white
  std::memcpy(image->data.data(), values, sizeof(values));
  auto back = writeAndRead(*image, dir / "f.png");
  ASSERT_TRUE(back);
  ASSERT_EQ(back->pixelType, sg::PixelType::UInt16);
  EXPECT_EQ(back->pixel<std::uint16_t>(0, 0)[0], 0);
  EXPECT_NEAR(back->pixel<std::uint16_t>(1, 0)[0], 32768, 1);
  EXPECT_EQ(back->pixel<std::uint16_t>(2, 0)[0], 65535);
}

TEST(ImageRoundTrip, EightBitsIntoExrReadBackAsFloat) {
  hes_test::TempDir dir;
  auto image = sg::Image::create(2, 1, 1, sg::PixelType::UInt8);
  image->data = {0, 255};
  auto back = writeAndRead(*image, dir / "u8.exr");
  ASSERT_TRUE(back);
  ASSERT_EQ(back->pixelType, sg::PixelType::Float32);
  EXPECT_EQ(back->pixel<float>(0, 0)[0], 0.0f);
  EXPECT_EQ(back->pixel<float>(1, 0)[0], 1.0f);
}

TEST(ImageRoundTrip, FormatsListEveryExtension) {
  hes::image::ImageReaderWriter plugin;
  std::vector<std::string> extensions;
  for (const auto& f : plugin.formats()) {
    EXPECT_TRUE(f.readsImages && f.writesImages) << f.extension;
    EXPECT_FALSE(f.readsNodes || f.writesNodes) << f.extension;
    extensions.push_back(f.extension);
  }
  // PNG is the png plugin's; readImageFile()/writeImageFile() above still take it directly.
  EXPECT_EQ(extensions, (std::vector<std::string>{"jpg", "jpeg", "tif", "tiff", "exr"}));
}

// The Registry writes to a temporary twin with the same extension and renames it: the format
// must still come out right, and nothing else may be left in the folder.
TEST(ImageRoundTrip, ThroughTheRegistry) {
  sg::Registry registry;
  hes_test::TempDir dir;
  auto original = gradient(20, 10, 3, sg::PixelType::UInt16);
  sg::WriteResult w = registry.writeImage(*original, dir / "out.TIF");
  ASSERT_TRUE(w.ok()) << w.message();
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path()))
    names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"out.TIF"});
  EXPECT_EQ(hes_test::readText(dir / "out.TIF").substr(0, 2), "II");  // a TIFF, by its magic
  sg::ImageResult r = registry.readImage(dir / "out.TIF");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(maxDifference(*original, *r.object()), 0.0);
}

TEST(ImageRoundTrip, HesConvConvertsPngToTiff) {
  hes_test::TempDir dir;
  auto original = gradient(30, 20, 4, sg::PixelType::UInt8);
  ASSERT_TRUE(hes::image::writeImageFile(*original, dir / "a.png", {}).ok());
  auto c = hes_test::run((hes_test::binDir() / "hes-conv").string(),
                         {(dir / "a.png").string(), (dir / "b.tif").string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  EXPECT_NE(c.out.find("30x20"), std::string::npos) << c.out;
  sg::ImageResult r = hes::image::readImageFile(dir / "b.tif", {});
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(maxDifference(*original, *r.object()), 0.0);
}

TEST(ImageRoundTrip, RefusesAnEmptyImage) {
  hes_test::TempDir dir;
  sg::Image empty;
  sg::WriteResult w = hes::image::writeImageFile(empty, dir / "empty.png", {});
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.message().find("empty.png"), std::string::npos) << w.message();
  EXPECT_NE(w.message().find("empty image"), std::string::npos) << w.message();
  // Dimensions without pixels (a reference by file name only) is empty too.
  sg::Image reference;
  reference.width = 4;
  reference.height = 4;
  reference.channels = 3;
  EXPECT_FALSE(hes::image::writeImageFile(reference, dir / "ref.png", {}).ok());
  // Channels PNG cannot hold: OpenImageIO's message comes through.
  auto six = gradient(4, 4, 6, sg::PixelType::UInt8);
  w = hes::image::writeImageFile(*six, dir / "six.png", {});
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.message().find("channels"), std::string::npos) << w.message();
}
