#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>

#include "PlyReader.h"
#include "PlyReaderWriter.h"
#include "PlyTestFile.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"

namespace fs = std::filesystem;

namespace {

using ply_test::cube;
using ply_test::PlyTestFile;

const std::string kFile = "/data/bad.ply";

sg::NodeResult read(const std::string& bytes) {
  return hes::ply::readPly(bytes, kFile, {});
}

// A refused read: an error (never "not handled"), naming the file, with `needle` in it.
void expectRefused(const sg::NodeResult& result, const std::string& needle) {
  ASSERT_EQ(result.status(), sg::ReadStatus::Error) << "accepted; wanted: " << needle;
  const std::string message = result.message();
  EXPECT_EQ(result.error().file, kFile);
  EXPECT_NE(message.find(needle), std::string::npos) << message;
}

// Header (line, column) of an error.
std::pair<std::uint32_t, std::uint32_t> position(const sg::NodeResult& result) {
  return {result.error().line, result.error().column};
}

PlyTestFile triangle(const std::string& format, const std::vector<double>& a,
                     const std::vector<double>& indices, const std::string& coordType = "float") {
  PlyTestFile file(format);
  file.header("element vertex 3")
      .header("property " + coordType + " x")
      .header("property " + coordType + " y")
      .header("property " + coordType + " z")
      .header("element face 1")
      .header("property list uchar int vertex_indices");
  file.values(coordType, a).end().values(coordType, {1, 0, 0}).end();
  file.values(coordType, {0, 1, 0}).end();
  file.value("uchar", double(indices.size())).values("int", indices).end();
  return file;
}

// --- header -----------------------------------------------------------------------------------

TEST(PlyBadInput, WrongMagicEmptyAndGarbage) {
  expectRefused(read(""), "empty file");
  expectRefused(read("plx\nformat ascii 1.0\nend_header\n"), "first line must be 'ply'");
  expectRefused(read("solid cube\nfacet normal 0 0 1\n"), "not a PLY file");
  std::mt19937 random(7);
  for (int trial = 0; trial < 50; ++trial) {
    std::string garbage(std::size_t(random() % 4096), '\0');
    for (char& c : garbage)
      c = char(random());
    const auto result = read(garbage);
    EXPECT_EQ(result.status(), sg::ReadStatus::Error);
    // Garbage after a valid magic line must fail in the header too, with a position.
    const auto withMagic = read("ply\n" + garbage);
    EXPECT_EQ(withMagic.status(), sg::ReadStatus::Error);
    EXPECT_GT(withMagic.error().line, 0u) << withMagic.message();
  }
}

TEST(PlyBadInput, HeaderErrorsGiveLineAndColumn) {
  struct Case {
    std::string text;
    std::string needle;
    std::uint32_t line, column;
  };
  const std::vector<Case> cases = {
      {"ply\nformat ascii 2.0\nend_header\n", "unsupported PLY version", 2, 14},
      {"ply\nformat binary_middle_endian 1.0\nend_header\n", "unknown PLY format", 2, 8},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float64 x\nproperty real y\n",
       "unknown property type 'real'", 5, 10},
      {"ply\nformat ascii 1.0\nproperty float x\nend_header\n", "before any 'element'", 3, 1},
      {"ply\nformat ascii 1.0\nelement vertex -4\nend_header\n", "non-negative integer", 3, 16},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int vertex_indices\n",
       "integer type", 4, 15},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float x\n",
       "already has a property 'x'", 5, 16},
      {"ply\nformat ascii 1.0\nelement vertex 1\n  bogus line\nend_header\n", "unexpected 'bogus'",
       4, 3},
      {"ply\nelement vertex 1\nend_header\n", "before the 'format' line", 2, 1},
      {"ply\nformat ascii 1.0\nelement vertex 0\n", "without an 'end_header'", 4, 1},
      {"ply\nend_header\n", "no 'format' line", 2, 1},
      {"ply\nformat ascii 1.0\nformat ascii 1.0\n", "second 'format'", 3, 1},
      {"ply\nformat ascii 1.0\nelement face 0\nend_header\n", "no 'vertex' element", 4, 1},
  };
  for (const auto& c : cases) {
    const auto result = read(c.text);
    SCOPED_TRACE(c.text);
    expectRefused(result, c.needle);
    EXPECT_EQ(position(result), std::make_pair(c.line, c.column)) << result.message();
  }
}

TEST(PlyBadInput, FaceIndicesMustBeAnIntegerList) {
  const auto result = read(
      "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nelement face 0\n"
      "property list uchar float vertex_indices\nend_header\n");
  expectRefused(result, "must be a list of integers");
  EXPECT_EQ(result.error().line, 6u);
}

// --- counts larger than the data --------------------------------------------------------------

TEST(PlyBadInput, CountsFarLargerThanTheFileAreRefusedBeforeReading) {
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    for (const std::string count : {"1000000000", "18446744073709551615", "4294967296"}) {
      PlyTestFile file(format);
      file.header("element vertex " + count)
          .header("property float x")
          .header("property float y")
          .header("property float z");
      file.values("float", {0, 0, 0}).end();
      const auto result = read(file.bytes());
      SCOPED_TRACE(format + " " + count);
      ASSERT_EQ(result.status(), sg::ReadStatus::Error);
      EXPECT_EQ(result.error().line, 3u) << result.message();
      EXPECT_EQ(result.error().column, 16u) << result.message();
    }
    PlyTestFile faces(format);
    faces.header("element vertex 3")
        .header("property float x")
        .header("property float y")
        .header("property float z")
        .header("element face 99999999")
        .header("property list uchar int vertex_indices");
    for (int i = 0; i < 3; ++i)
      faces.values("float", {0, 0, double(i)}).end();
    faces.value("uchar", 3).values("int", {0, 1, 2}).end();
    expectRefused(read(faces.bytes()), "element 'face' declares 99999999 records");
  }
}

TEST(PlyBadInput, ListLengthLargerThanTheRestOfTheData) {
  for (const std::string format : {"ascii", "binary_little_endian"}) {
    PlyTestFile file(format);
    file.header("element vertex 3")
        .header("property float x")
        .header("property float y")
        .header("property float z")
        .header("element face 1")
        .header("property list uint int vertex_indices");
    for (int i = 0; i < 3; ++i)
      file.values("float", {0, 0, double(i)}).end();
    file.value("uint", 4000000000.0).values("int", {0, 1, 2}).end();
    expectRefused(read(file.bytes()), "face 0: 4000000000 vertex indices run past the end");

    PlyTestFile unknown(format);
    unknown.header("element vertex 0")
        .header("property float x")
        .header("property float y")
        .header("property float z")
        .header("element range_grid 1")
        .header("property list int int vertex_indices");
    unknown.value("int", 2000000000.0).end();
    expectRefused(read(unknown.bytes()), "range_grid 0: list 'vertex_indices' of 2000000000");
  }
}

// --- truncated bodies -------------------------------------------------------------------------

TEST(PlyBadInput, TruncatedBinaryNamesTheByteOffset) {
  const std::string whole = cube("binary_little_endian").bytes();
  const std::size_t header = cube("binary_little_endian").headerSize();
  const std::size_t faces = header + 8 * 12;  // where the faces start
  for (std::size_t cut = faces + 1; cut < whole.size(); ++cut) {
    const auto result = read(whole.substr(0, cut));
    SCOPED_TRACE(cut);
    if (cut - faces < 6) {
      // Fewer bytes than the 6 faces' list counts alone: refused before reading, at the count.
      expectRefused(result, "element 'face' declares 6 records of at least 1 bytes");
      EXPECT_EQ(position(result), std::make_pair(8u, 14u));
      continue;
    }
    expectRefused(result, "face ");
    EXPECT_GE(result.error().byteOffset, std::int64_t(faces)) << result.message();
    EXPECT_LE(result.error().byteOffset, std::int64_t(cut)) << result.message();
    EXPECT_NE(result.message().find(": byte "), std::string::npos) << result.message();
  }
  // The last face's last index is cut: its list length (1 byte, then 4 ints) no longer fits.
  const auto last = read(whole.substr(0, whole.size() - 1));
  expectRefused(last, "face 5: 4 vertex indices run past the end of the data");
  EXPECT_EQ(last.error().byteOffset, std::int64_t(whole.size() - 17));
  // Cut in the vertices: refused up front, the 8 vertices no longer fit.
  const auto early = read(whole.substr(0, header + 20));
  expectRefused(early, "element 'vertex' declares 8 records");
}

TEST(PlyBadInput, TruncatedAsciiNamesTheLine) {
  const std::string whole = cube("ascii").bytes();
  // The last face, "4 3 0 4 7", loses its last index.
  const auto result = read(whole.substr(0, whole.size() - 2));
  expectRefused(result, "face 5: unexpected end of file");
  EXPECT_EQ(result.error().line, 24u) << result.message();
  // Its list length no longer fits what is left: refused before reading the indices.
  const auto shorter = read(whole.substr(0, whole.size() - 6));
  expectRefused(shorter, "face 5: 4 vertex indices run past the end of the data");
  EXPECT_EQ(shorter.error().line, 24u) << shorter.message();

  std::string bad = whole;
  bad.replace(bad.find("\n1 1 0\n") + 3, 1, "x");
  const auto token = read(bad);
  expectRefused(token, "vertex 2: expected a number, found 'x'");
  EXPECT_EQ(token.error().line, 13u) << token.message();
}

// --- values -----------------------------------------------------------------------------------

TEST(PlyBadInput, NonFiniteCoordinatesNameTheVertex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    SCOPED_TRACE(format);
    expectRefused(read(triangle(format, {0, nan, 0}, {0, 1, 2}).bytes()),
                  "vertex 0: coordinate y is not a finite float (nan)");
    expectRefused(read(triangle(format, {0, 0, -inf}, {0, 1, 2}).bytes()),
                  "vertex 0: coordinate z is not a finite float (-inf)");
    // Finite as a double, not as the float the scene graph holds.
    expectRefused(read(triangle(format, {1e300, 0, 0}, {0, 1, 2}, "double").bytes()),
                  "vertex 0: coordinate x is not a finite float (1e+300)");
  }
  const auto ascii = read(triangle("ascii", {0, nan, 0}, {0, 1, 2}).bytes());
  EXPECT_EQ(ascii.error().line, 10u) << ascii.message();
  const auto binary = read(triangle("binary_little_endian", {0, 0, nan}, {0, 1, 2}).bytes());
  EXPECT_EQ(binary.error().byteOffset,
            std::int64_t(triangle("binary_little_endian", {}, {}).headerSize() + 8))
      << binary.message();
}

TEST(PlyBadInput, FaceIndicesOutOfRangeOrNegative) {
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    SCOPED_TRACE(format);
    expectRefused(read(triangle(format, {0, 0, 0}, {0, 1, 3}).bytes()),
                  "face 0: vertex index 3 is out of range (the file has 3 vertices)");
    expectRefused(read(triangle(format, {0, 0, 0}, {0, -1, 2}).bytes()),
                  "face 0: vertex index -1 is negative");
    expectRefused(read(triangle(format, {0, 0, 0}, {0, 2147483647.0, 2}).bytes()),
                  "vertex index 2147483647 is out of range");
  }
  const auto ascii = read(triangle("ascii", {0, 0, 0}, {0, 1, 7}).bytes());
  EXPECT_EQ(ascii.error().line, 13u);
  EXPECT_EQ(ascii.error().column, 7u);
}

TEST(PlyBadInput, AsciiIntegersMustFitTheirType) {
  PlyTestFile file("ascii");
  file.header("element vertex 3")
      .header("property float x")
      .header("property float y")
      .header("property float z")
      .header("element face 1")
      .header("property list uchar int vertex_indices");
  for (int i = 0; i < 3; ++i)
    file.values("float", {0, 0, double(i)}).end();
  file.value("int", 300).values("int", {0, 1, 2}).end();
  expectRefused(read(file.bytes()), "face 0: 300 does not fit in a uchar");
  std::string text = triangle("ascii", {0, 0, 0}, {0, 1, 2}).bytes();
  text.replace(text.rfind("3 0 1 2"), 7, "3 0 1.5 2");
  expectRefused(read(text), "face 0: expected an integer, found '1.5'");
}

TEST(PlyBadInput, MissingCoordinatesOrDuplicateElements) {
  expectRefused(read("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                     "y\nend_header\n0 0\n"),
                "no scalar x, y and z");
  expectRefused(read("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float "
                     "y\nproperty float z\nelement vertex 0\nproperty float x\nend_header\n"),
                "a second 'vertex' element");
}

// Elements without properties hold no data: a huge count must not spin.
TEST(PlyBadInput, HugeCountsOfEmptyElementsCostNothing) {
  auto g = ply_test::geometryOf(
      read("ply\nformat binary_little_endian 1.0\nelement nothing 18446744073709551615\n"
           "element vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 18446744073709551615\nend_header\n"));
  ASSERT_TRUE(g);
  EXPECT_TRUE(g->vertices.empty());
}

// Every prefix of a valid file is refused cleanly or read; none crashes (ASan/UBSan builds
// make this meaningful).
TEST(PlyBadInput, EveryPrefixOfAValidFileIsHandled) {
  for (const std::string format : {"ascii", "binary_big_endian"}) {
    const std::string whole = cube(format, "double", "ushort", "uint").bytes();
    // (An ASCII file without its final line break is still whole.)
    const std::size_t complete = format == "ascii" ? whole.size() - 1 : whole.size();
    for (std::size_t n = 0; n < complete; ++n) {
      const auto result = read(whole.substr(0, n));
      EXPECT_EQ(result.status(), sg::ReadStatus::Error) << format << " prefix " << n;
    }
    EXPECT_TRUE(read(whole).ok());
  }
}

// --- files and the command line -----------------------------------------------------------

TEST(PlyBadInput, UnreadablePathsNameTheFile) {
  hes_test::TempDir dir;
  hes::ply::PlyReaderWriter plugin;
  const auto missing = plugin.readNode(dir / "missing.ply", {});
  EXPECT_EQ(missing.status(), sg::ReadStatus::NotFound);
  EXPECT_NE(missing.message().find("missing.ply"), std::string::npos) << missing.message();
  fs::create_directory(dir / "folder.ply");
  const auto folder = plugin.readNode(dir / "folder.ply", {});
  EXPECT_EQ(folder.status(), sg::ReadStatus::Error);
  EXPECT_NE(folder.message().find("folder.ply"), std::string::npos) << folder.message();
}

struct BadFile {
  std::string name;
  std::string bytes;
  std::string needle;  // in hes-conv's message
};

std::vector<BadFile> badFiles() {
  const std::string binary = cube("binary_little_endian").bytes();
  std::string hugeCount = cube("binary_little_endian").bytes();
  hugeCount.replace(hugeCount.find("vertex 8"), 8, "vertex 800000000");
  return {
      {"truncated.ply", binary.substr(0, binary.size() - 5), ": byte "},
      {"garbage.ply", std::string("\x89\x01\xff garbage \x00 bytes", 19), ":1:1: not a PLY file"},
      {"magic.ply", "PLY\nformat ascii 1.0\nend_header\n", ":1:1:"},
      {"huge.ply", hugeCount, ":4:16: element 'vertex' declares 800000000"},
      {"nan.ply", triangle("ascii", {0, std::nan(""), 0}, {0, 1, 2}).bytes(), ":10:"},
      {"index.ply", triangle("ascii", {0, 0, 0}, {0, 1, 9}).bytes(), ":13:7:"},
      {"version.ply", "ply\nformat ascii 1.1\nend_header\n", ":2:14:"},
  };
}

TEST(PlyBadInput, HesConvFailsCleanlyAndLeavesNoOutput) {
  const fs::path conv = hes_test::binDir() / "hes-conv";
  ASSERT_TRUE(fs::exists(conv)) << conv;
  for (const auto& bad : badFiles()) {
    SCOPED_TRACE(bad.name);
    hes_test::TempDir dir;
    hes_test::writeText(dir / bad.name, bad.bytes);
    const fs::path out = dir / "out.ply";
    const auto result = hes_test::run(conv.string(), {(dir / bad.name).string(), out.string()});
    EXPECT_NE(result.exitCode, 0);
    EXPECT_NE(result.err.find((dir / bad.name).string()), std::string::npos) << result.err;
    EXPECT_NE(result.err.find(bad.needle), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(out));
    // Nothing else either: no temporary twin of the output.
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir.path()))
      ++entries;
    EXPECT_EQ(entries, 1u);
  }
}

TEST(PlyBadInput, HesConvReportsAMissingInput) {
  hes_test::TempDir dir;
  const auto result = hes_test::run((hes_test::binDir() / "hes-conv").string(),
                                    {(dir / "absent.ply").string(), (dir / "out.ply").string()});
  EXPECT_NE(result.exitCode, 0);
  EXPECT_NE(result.err.find("absent.ply"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir / "out.ply"));
}

}  // namespace
