#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <random>
#include <variant>

#include "PngReader.h"
#include "PngTestFiles.h"
#include "PngWriter.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"

namespace fs = std::filesystem;
using png_test::bigEndian;
using png_test::chunk;
using png_test::pngClaiming;
using png_test::signature;

namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A failure naming the file; returns its diagnostic.
sg::Diagnostic failure(const std::string& bytes, const std::string& name = "bad.png",
                       const sg::Options& options = {}) {
  sg::ImageResult r = hes::png::readPng(bytes, name, options);
  EXPECT_EQ(r.status(), sg::ReadStatus::Error);
  EXPECT_FALSE(r.object());
  EXPECT_TRUE(contains(r.message(), name)) << r.message();
  return r.error();
}

// 64 x 48 RGB of noise: it does not compress, so its pixel data spans two IDAT chunks.
std::string sample() {
  auto image = sg::Image::create(64, 48, 3, sg::PixelType::UInt8);
  std::mt19937 random(7);
  for (auto& b : image->data)
    b = std::uint8_t(random());
  return std::get<std::string>(hes::png::encodePng(*image, "sample.png", {}));
}

// Where each chunk of a well-formed file starts.
std::vector<std::pair<std::string, std::size_t>> chunks(const std::string& png) {
  std::vector<std::pair<std::string, std::size_t>> list;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t length = std::uint32_t(static_cast<unsigned char>(png[at])) << 24 |
                                 std::uint32_t(static_cast<unsigned char>(png[at + 1])) << 16 |
                                 std::uint32_t(static_cast<unsigned char>(png[at + 2])) << 8 |
                                 std::uint32_t(static_cast<unsigned char>(png[at + 3]));
    list.emplace_back(png.substr(at + 4, 4), at);
    at += 12 + length;
  }
  return list;
}

}  // namespace

TEST(PngBadInput, TruncatedAtEveryKindOfPlace) {
  const std::string good = sample();
  const auto layout = chunks(good);
  ASSERT_GE(layout.size(), 3u);
  ASSERT_EQ(layout[1].first, "IDAT");
  const std::size_t idat = layout[1].second;
  const std::size_t iend = layout.back().second;
  // In the signature, in IHDR's length, type, data and CRC, at IDAT's start, inside its data,
  // one byte before its end.
  for (std::size_t keep :
       {std::size_t(4), std::size_t(10), std::size_t(14), std::size_t(20), std::size_t(31), idat,
        idat + 6, idat + 100, (idat + iend) / 2, iend - 1}) {
    SCOPED_TRACE(keep);
    const sg::Diagnostic d = failure(good.substr(0, keep));
    if (keep < 8) continue;  // not even a signature
    EXPECT_TRUE(contains(d.message, "truncated")) << d.message;
    EXPECT_EQ(d.byteOffset, std::int64_t(keep));
  }
  const sg::Diagnostic inData = failure(good.substr(0, idat + 100));
  EXPECT_TRUE(contains(inData.message, "chunk IDAT at byte " + std::to_string(idat)))
      << inData.message;
}

// The pixels are all there when only IEND is cut: the image loads, with a warning.
TEST(PngBadInput, MissingEndLoadsWithAWarning) {
  const std::string good = sample();
  sg::ImageResult r = hes::png::readPng(good.substr(0, good.size() - 12), "noend.png", {});
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r.object()->width, 64);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(contains(r.warnings[0].format(), "noend.png")) << r.warnings[0].format();
  EXPECT_TRUE(contains(r.warnings[0].message, "truncated")) << r.warnings[0].message;
}

TEST(PngBadInput, GarbageEmptyAndWrongMagic) {
  EXPECT_TRUE(contains(failure(std::string(500, 'z')).message, "PNG signature"));
  EXPECT_TRUE(contains(failure("").message, "empty"));
  std::string bytes = pngClaiming(4, 4);
  bytes[3] = 'X';  // \x89PNX
  const sg::Diagnostic magic = failure(bytes);
  EXPECT_TRUE(contains(magic.message, "PNG signature")) << magic.message;
  EXPECT_EQ(magic.byteOffset, 0);
  // A signature followed by garbage: the first chunk is not IHDR.
  failure(signature() + std::string(100, '\x42'));
  // Random bytes behind a valid header: libpng's inflate refuses them.
  failure(signature() +
          chunk("IHDR", bigEndian(8) + bigEndian(8) + std::string("\x08\x00\0\0\0", 5)) +
          chunk("IDAT", std::string(40, '\x5a')) + chunk("IEND", ""));
}

TEST(PngBadInput, ImpossibleHeaderValues) {
  // Bit depth 3, colour type 5, width 0: each is refused, naming IHDR.
  for (const std::string& ihdr : {bigEndian(4) + bigEndian(4) + std::string("\x03\x00\0\0\0", 5),
                                  bigEndian(4) + bigEndian(4) + std::string("\x08\x05\0\0\0", 5),
                                  bigEndian(0) + bigEndian(4) + std::string("\x08\x02\0\0\0", 5)}) {
    const sg::Diagnostic d = failure(signature() + chunk("IHDR", ihdr) +
                                     chunk("IDAT", std::string(16, '\0')) + chunk("IEND", ""));
    EXPECT_TRUE(contains(d.message, "IHDR")) << d.message;
  }
}

// 100000 x 100000 RGB is 30 GB: refused from the header, before any pixel memory is taken.
TEST(PngBadInput, HugeClaimedResolutionIsRefusedBeforeAllocating) {
  const sg::Diagnostic d = failure(pngClaiming(100000, 100000));
  EXPECT_TRUE(contains(d.message, "100000x100000")) << d.message;
  EXPECT_TRUE(contains(d.message, "image.maxBytes")) << d.message;
  // Within the cap but far more than the file could hold compressed.
  const sg::Diagnostic small = failure(pngClaiming(8000, 8000));
  EXPECT_TRUE(contains(small.message, "8000x8000")) << small.message;
  EXPECT_TRUE(contains(small.message, "the file has only")) << small.message;
}

// A text chunk whose length says 1.8 GB in a 60-byte file (found by fuzz_png: libpng as Debian
// builds it allocated the claimed length) is a truncated file, not an allocation.
TEST(PngBadInput, AncillaryChunkClaimingMoreThanTheFile) {
  const std::string ihdr = bigEndian(2) + bigEndian(2) + std::string("\x08\x04\0\0\0", 5);
  const std::string bytes =
      signature() + chunk("IHDR", ihdr) + bigEndian(0x6d656ee3u) + "tEXt" + "some text";
  const sg::Diagnostic d = failure(bytes);
  EXPECT_TRUE(contains(d.message, "tEXt")) << d.message;
}

TEST(PngBadInput, MaxBytesOptionLowersTheCap) {
  const std::string png = sample();  // 64 x 48 x 3 = 9216 bytes
  sg::Options tight;
  tight.set("image.maxBytes", "9215");
  EXPECT_TRUE(contains(failure(png, "tight.png", tight).message, "9215"));
  tight.set("image.maxBytes", "9216");
  EXPECT_TRUE(hes::png::readPng(png, "tight.png", tight).ok());
}

TEST(PngBadInput, CrcErrorsInCriticalChunks) {
  const std::string good = sample();
  const auto layout = chunks(good);
  for (const auto& [type, at] : layout) {
    if (type == "IEND") continue;  // after the pixels: a warning (see MissingEnd...)
    SCOPED_TRACE(type);
    std::string bad = good;
    bad[at + 8] = char(bad[at + 8] ^ 0x01);  // the first data byte; the CRC no longer matches
    const sg::Diagnostic d = failure(bad);
    EXPECT_TRUE(contains(d.message, type)) << d.message;
    EXPECT_GT(d.byteOffset, std::int64_t(at));
  }
}

TEST(PngBadInput, UnreadablePaths) {
  hes_test::TempDir dir;
  sg::ImageResult missing = hes::png::readPngFile(dir / "missing.png", {});
  EXPECT_EQ(missing.status(), sg::ReadStatus::NotFound);
  EXPECT_TRUE(contains(missing.message(), "missing.png"));

  fs::create_directory(dir / "folder.png");
  sg::ImageResult folder = hes::png::readPngFile(dir / "folder.png", {});
  EXPECT_EQ(folder.status(), sg::ReadStatus::Error);
  EXPECT_TRUE(contains(folder.message(), "folder")) << folder.message();

  const fs::path locked = dir / "locked.png";
  hes_test::writeText(locked, sample());
  fs::permissions(locked, fs::perms::none);
  // Root reads a file whatever its mode; a path through a file is unreadable for everyone.
  const bool root = ::access(locked.c_str(), R_OK) == 0;
  const fs::path unreadable = root ? locked / "inner.png" : locked;
  sg::ImageResult denied = hes::png::readPngFile(unreadable, {});
  EXPECT_FALSE(denied.ok());
  EXPECT_TRUE(contains(denied.message(), unreadable.string())) << denied.message();

  hes_test::writeText(dir / "zero.png", "");
  sg::ImageResult zero = hes::png::readPngFile(dir / "zero.png", {});
  EXPECT_EQ(zero.status(), sg::ReadStatus::Error);
  EXPECT_TRUE(contains(zero.message(), "zero.png")) << zero.message();
}

TEST(PngBadInput, HesConvFailsWithoutLeavingAnOutput) {
  hes_test::TempDir dir;
  const std::string good = sample();
  std::string crc = good;
  crc[20] = char(crc[20] ^ 0x10);
  const std::array<std::pair<const char*, std::string>, 5> inputs{{
      {"truncated.png", good.substr(0, good.size() / 2)},
      {"garbage.png", std::string(300, '\x42')},
      {"huge.png", pngClaiming(100000, 100000)},
      {"crc.png", crc},
      {"zero.png", ""},
  }};
  for (const auto& [name, content] : inputs) {
    SCOPED_TRACE(name);
    hes_test::writeText(dir / name, content);
    for (const char* out : {"out.tif", "out.png"}) {
      auto c = hes_test::run((hes_test::binDir() / "hes-conv").string(),
                             {(dir / name).string(), (dir / out).string()});
      EXPECT_NE(c.exitCode, 0);
      EXPECT_TRUE(contains(c.err, (dir / name).string())) << c.err;
      EXPECT_FALSE(fs::exists(dir / out));
    }
    fs::remove(dir / name);
    EXPECT_TRUE(fs::is_empty(dir.path())) << "a temporary file was left behind";
  }
}
