#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <filesystem>

#include "ImageFileReader.h"
#include "ImageTestPatterns.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"

namespace fs = std::filesystem;

namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string failureMessage(const fs::path& file, const sg::Options& options = {}) {
  sg::ImageResult r = hes::image::readImageFile(file, options);
  EXPECT_EQ(r.status(), sg::ReadStatus::Error) << file;
  EXPECT_FALSE(r.object());
  EXPECT_TRUE(contains(r.message(), file.string())) << r.message();
  return r.message();
}

// PNG chunks carry a CRC-32 that libpng checks: a header must have the right one to be believed.
std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k)
      crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string bigEndian(std::uint32_t v) {
  return {char(v >> 24), char((v >> 16) & 0xff), char((v >> 8) & 0xff), char(v & 0xff)};
}

std::string chunk(const std::string& type, const std::string& data) {
  return bigEndian(std::uint32_t(data.size())) + type + data + bigEndian(crc32(type + data));
}

// A well-formed PNG header that claims width x height RGB pixels, and a token of data.
std::string pngClaiming(std::uint32_t width, std::uint32_t height) {
  const std::string signature("\x89PNG\r\n\x1a\n", 8);
  const std::string ihdr = bigEndian(width) + bigEndian(height) + std::string("\x08\x02\0\0\0", 5);
  return signature + chunk("IHDR", ihdr) + chunk("IDAT", std::string(16, '\0')) + chunk("IEND", "");
}

}  // namespace

TEST(ImageBadInput, TruncatedPngIsAnErrorNamingTheFile) {
  hes_test::TempDir dir;
  const fs::path good = image_test::writeSamplePng(dir.path());
  const std::string bytes = hes_test::readText(good);
  ASSERT_GT(bytes.size(), 100u);
  // Cut inside the pixel data, and cut inside the header.
  for (std::size_t keep : {bytes.size() / 2, std::size_t(20)}) {
    SCOPED_TRACE(keep);
    const fs::path cut = dir / ("cut" + std::to_string(keep) + ".png");
    hes_test::writeText(cut, bytes.substr(0, keep));
    failureMessage(cut);
  }
}

TEST(ImageBadInput, GarbageWithAPngExtension) {
  hes_test::TempDir dir;
  hes_test::writeText(dir / "garbage.png", std::string(500, 'z'));
  failureMessage(dir / "garbage.png");
  hes_test::writeText(dir / "empty.png", "");
  failureMessage(dir / "empty.png");
}

TEST(ImageBadInput, WrongMagic) {
  hes_test::TempDir dir;
  std::string bytes = pngClaiming(4, 4);
  bytes[3] = 'X';  // \x89PNX
  hes_test::writeText(dir / "magic.png", bytes);
  failureMessage(dir / "magic.png");
  // A TIFF extension on PNG-looking garbage, and a PNG named .exr.
  hes_test::writeText(dir / "magic.tif", bytes);
  failureMessage(dir / "magic.tif");
  hes_test::writeText(dir / "magic.exr", std::string("v/1\x01", 4) + std::string(40, '\x7f'));
  failureMessage(dir / "magic.exr");
}

// 100000 x 100000 RGB is 30 GB: refused from the header, before any pixel memory is taken.
TEST(ImageBadInput, HugeClaimedResolutionIsRefusedBeforeAllocating) {
  hes_test::TempDir dir;
  hes_test::writeText(dir / "huge.png", pngClaiming(100000, 100000));
  const std::string message = failureMessage(dir / "huge.png");
  EXPECT_TRUE(contains(message, "100000x100000")) << message;
  EXPECT_TRUE(contains(message, "image.maxBytes")) << message;
}

TEST(ImageBadInput, MaxBytesOptionLowersTheCap) {
  hes_test::TempDir dir;
  const fs::path png = image_test::writeSamplePng(dir.path());  // 64 x 48 x 3 = 9216 bytes
  sg::Options tight;
  tight.set("image.maxBytes", "9215");
  EXPECT_TRUE(contains(failureMessage(png, tight), "9215"));
  tight.set("image.maxBytes", "9216");
  EXPECT_TRUE(hes::image::readImageFile(png, tight).ok());
}

TEST(ImageBadInput, UnreadablePaths) {
  hes_test::TempDir dir;
  sg::ImageResult missing = hes::image::readImageFile(dir / "missing.png", {});
  EXPECT_EQ(missing.status(), sg::ReadStatus::NotFound);
  EXPECT_TRUE(contains(missing.message(), "missing.png"));

  fs::create_directory(dir / "folder.png");
  EXPECT_TRUE(contains(failureMessage(dir / "folder.png"), "folder"));

  const fs::path locked = image_test::writeSamplePng(dir.path());
  fs::permissions(locked, fs::perms::none);
  // Root reads a file whatever its mode; a path through a file is unreadable for everyone.
  const bool root = ::access(locked.c_str(), R_OK) == 0;
  const fs::path unreadable = root ? locked / "inner.png" : locked;
  sg::ImageResult denied = hes::image::readImageFile(unreadable, {});
  EXPECT_FALSE(denied.ok());
  EXPECT_TRUE(contains(denied.message(), unreadable.string())) << denied.message();
}

TEST(ImageBadInput, HesConvFailsWithoutLeavingAnOutput) {
  hes_test::TempDir dir;
  const std::string good = hes_test::readText(image_test::writeSamplePng(dir.path()));
  fs::remove(dir / "sample.png");
  const std::array<std::pair<const char*, std::string>, 3> inputs{{
      {"truncated.png", good.substr(0, good.size() / 2)},
      {"garbage.png", std::string(300, '\x42')},
      {"huge.png", pngClaiming(100000, 100000)},
  }};
  for (const auto& [name, content] : inputs) {
    SCOPED_TRACE(name);
    hes_test::writeText(dir / name, content);
    auto c = hes_test::run((hes_test::binDir() / "hes-conv").string(),
                           {(dir / name).string(), (dir / "out.tif").string()});
    EXPECT_NE(c.exitCode, 0);
    EXPECT_TRUE(contains(c.err, name)) << c.err;
    EXPECT_FALSE(fs::exists(dir / "out.tif"));
    fs::remove(dir / name);
    EXPECT_TRUE(fs::is_empty(dir.path())) << "a temporary file was left behind";
  }
}
