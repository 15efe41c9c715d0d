#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include "StlReader.h"
#include "StlReaderWriter.h"
#include "StlTestFiles.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/FileIO.h"

namespace fs = std::filesystem;
using stl_test::binaryStl;
using stl_test::Facet;

namespace {

const char* kAscii =
    "solid cut\n"             // 1
    "  facet normal 0 0 1\n"  // 2
    "    outer loop\n"        // 3
    "      vertex 0 0 0\n"    // 4
    "      vertex 1 0 0\n"    // 5
    "      vertex 0 1 0\n"    // 6
    "    endloop\n"           // 7
    "  endfacet\n"            // 8
    "  facet normal 0 0 1\n"  // 9
    "    outer loop\n"        // 10
    "      vertex 0 0 1\n"    // 11
    "      vertex 1 0 1\n"    // 12
    "      vertex 0 1 1\n"    // 13
    "    endloop\n"           // 14
    "  endfacet\n"            // 15
    "endsolid cut\n";         // 16

std::vector<Facet> someFacets(int n) {
  std::vector<Facet> facets;
  for (int i = 0; i < n; ++i)
    facets.push_back({{0, 0, 1}, {{{0, 0, float(i)}, {1, 0, float(i)}, {0, 1, float(i)}}}});
  return facets;
}

sg::Diagnostic failure(std::string_view bytes, const std::string& name = "bad.stl") {
  sg::NodeResult r = hes::stl::readStl(bytes, name, {});
  EXPECT_EQ(r.status(), sg::ReadStatus::Error) << "expected a failure";
  EXPECT_FALSE(r.object());
  EXPECT_EQ(r.error().file, name);
  return r.error();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(StlBadInput, TruncatedBinaryNamesTheFirstIncompleteFacet) {
  const std::string whole = binaryStl(someFacets(10));
  const sg::Diagnostic d = failure(whole.substr(0, 84 + 6 * 50 + 20));
  EXPECT_EQ(d.byteOffset, 84 + 6 * 50);
  EXPECT_TRUE(contains(d.message, "truncated")) << d.format();
  EXPECT_TRUE(contains(d.format(), "bad.stl")) << d.format();
}

TEST(StlBadInput, TruncatedLiverIsRefused) {
  auto bytes = sg::readFileBytes(stl_test::liverStl());
  ASSERT_TRUE(std::holds_alternative<std::string>(bytes));
  const std::string& whole = std::get<std::string>(bytes);
  const sg::Diagnostic d = failure(std::string_view(whole).substr(0, whole.size() / 2));
  EXPECT_GT(d.byteOffset, 84);
  EXPECT_TRUE(contains(d.message, "49992")) << d.format();
}

TEST(StlBadInput, TruncatedAsciiReportsTheLine) {
  const std::string text(kAscii);
  // Cut in the middle of the second facet's second vertex (line 12).
  const std::size_t cut = text.find("vertex 1 0 1") + 9;
  const sg::Diagnostic d = failure(text.substr(0, cut));
  EXPECT_EQ(d.line, 12u) << d.format();
  EXPECT_TRUE(contains(d.message, "facet 2")) << d.format();
  EXPECT_TRUE(contains(d.message, "truncated")) << d.format();
  EXPECT_EQ(d.format().rfind("bad.stl:12:", 0), 0u) << d.format();
}

TEST(StlBadInput, AsciiWithoutEndsolidIsTruncated) {
  const std::string text(kAscii);
  const sg::Diagnostic d = failure(text.substr(0, text.find("endsolid")));
  EXPECT_EQ(d.line, 16u) << d.format();
  EXPECT_TRUE(contains(d.message, "endsolid")) << d.format();
}

TEST(StlBadInput, AsciiMisspeltKeywordIsReportedWhereItIs) {
  std::string text(kAscii);
  text.replace(text.find("endloop"), 7, "endlop!");
  const sg::Diagnostic d = failure(text);
  EXPECT_EQ(d.line, 7u);
  EXPECT_EQ(d.column, 5u);
  EXPECT_TRUE(contains(d.message, "endloop")) << d.format();
  EXPECT_TRUE(contains(d.message, "endlop!")) << d.format();
}

TEST(StlBadInput, AsciiNonNumberAndTooFewVertices) {
  std::string text(kAscii);
  text.replace(text.find("vertex 1 0 0"), 12, "vertex 1 x 0");
  sg::Diagnostic d = failure(text);
  EXPECT_EQ(d.line, 5u);
  EXPECT_TRUE(contains(d.message, "'x'")) << d.format();

  std::string two(kAscii);
  two.erase(two.find("      vertex 0 1 0\n"), 19);
  d = failure(two);
  EXPECT_EQ(d.line, 6u) << d.format();
  EXPECT_TRUE(contains(d.message, "2 vertices")) << d.format();
}

TEST(StlBadInput, GarbageIsRefused) {
  std::mt19937 random(7);
  std::string noise(1000, '\0');
  for (char& c : noise)
    c = char(random() & 0xff);
  noise[0] = 'x';  // not "solid"
  const sg::Diagnostic d = failure(noise);
  EXPECT_TRUE(contains(d.message, "not an STL file")) << d.format();
  EXPECT_TRUE(contains(failure("short junk").message, "not an STL file"));
  EXPECT_TRUE(contains(failure("").message, "not an STL file"));
  // Text that is not STL, starting with "solid" or not.
  EXPECT_EQ(failure("solid x\nhello world\n").line, 2u);
  EXPECT_TRUE(contains(failure("solidly built\n").message, "'solidly'"));
}

TEST(StlBadInput, CountFarLargerThanTheFileIsRefusedBeforeAllocating) {
  std::string bytes = binaryStl(someFacets(2));
  bytes[80] = bytes[81] = bytes[82] = char(0xff);
  bytes[83] = char(0x7f);
  const sg::Diagnostic d = failure(bytes);
  EXPECT_EQ(d.byteOffset, 80);
  EXPECT_TRUE(contains(d.message, std::to_string(0x7fffffffu))) << d.format();
  EXPECT_TRUE(contains(d.message, "only " + std::to_string(bytes.size()))) << d.format();
}

TEST(StlBadInput, NonFiniteBinaryCoordinateNamesTheFacet) {
  std::string bytes = binaryStl(someFacets(5));
  stl_test::putFloat(bytes, 84 + 2 * 50 + 12 + 4 * 4, std::numeric_limits<float>::quiet_NaN());
  sg::Diagnostic d = failure(bytes);
  EXPECT_TRUE(contains(d.message, "facet 3")) << d.format();
  EXPECT_EQ(d.byteOffset, 84 + 2 * 50 + 12);

  bytes = binaryStl(someFacets(5));
  stl_test::putFloat(bytes, 84 + 4 * 50 + 40, std::numeric_limits<float>::infinity());
  EXPECT_TRUE(contains(failure(bytes).message, "facet 5"));
}

TEST(StlBadInput, NonFiniteAsciiCoordinateNamesTheFacetAndLine) {
  std::string text(kAscii);
  text.replace(text.find("vertex 0 1 1"), 12, "vertex 0 nan 1");
  sg::Diagnostic d = failure(text);
  EXPECT_EQ(d.line, 13u);
  EXPECT_TRUE(contains(d.message, "facet 2")) << d.format();
  EXPECT_TRUE(contains(d.message, "finite")) << d.format();

  std::string huge(kAscii);
  huge.replace(huge.find("vertex 0 1 0"), 12, "vertex 0 1e39 0");  // beyond float
  d = failure(huge);
  EXPECT_EQ(d.line, 6u);
  EXPECT_TRUE(contains(d.message, "finite")) << d.format();
}

TEST(StlBadInput, NaNNormalIsOnlyRecomputed) {
  std::string text(kAscii);
  text.replace(text.find("facet normal 0 0 1"), 18, "facet normal nan 0 inf");
  sg::NodeResult r = hes::stl::readStl(text, "n.stl", {});
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(stl_test::trianglesOf(r.object()).size(), 2u);
}

TEST(StlBadInput, UnreadablePathsAreReportedByName) {
  hes::stl::StlReaderWriter plugin;
  hes_test::TempDir dir;
  sg::NodeResult missing = plugin.readNode(dir / "missing.stl", {});
  EXPECT_EQ(missing.status(), sg::ReadStatus::NotFound);
  EXPECT_TRUE(contains(missing.message(), "missing.stl"));

  sg::NodeResult folder = plugin.readNode(dir.path(), {});
  EXPECT_EQ(folder.status(), sg::ReadStatus::Error);
  EXPECT_TRUE(contains(folder.message(), "folder")) << folder.message();
  EXPECT_TRUE(contains(folder.message(), dir.path().string())) << folder.message();

  const fs::path locked = dir / "locked.stl";
  hes_test::writeText(locked, kAscii);
  fs::permissions(locked, fs::perms::none);
  // Root reads a file whatever its mode; a path through a file is unreadable for everyone.
  const bool root = ::access(locked.c_str(), R_OK) == 0;
  const fs::path unreadable = root ? locked / "inner.stl" : locked;
  sg::NodeResult denied = plugin.readNode(unreadable, {});
  EXPECT_FALSE(denied.ok());
  EXPECT_TRUE(contains(denied.message(), unreadable.string())) << denied.message();
}

namespace {

struct Conversion {
  hes_test::CommandResult command;
  bool outputExists = false;
  std::vector<std::string> leftovers;  // anything in the folder besides the input
};

Conversion convert(const hes_test::TempDir& dir, const std::string& input,
                   const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{(dir / input).string(), (dir / "out.stl").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  Conversion c;
  c.command = hes_test::run((hes_test::binDir() / "hes-conv").string(), args);
  c.outputExists = fs::exists(dir / "out.stl");
  for (const auto& e : fs::directory_iterator(dir.path()))
    if (e.path().filename() != input) c.leftovers.push_back(e.path().filename().string());
  return c;
}

}  // namespace

TEST(StlBadInput, HesConvFailsCleanlyOnEachBadFile) {
  const std::string whole = binaryStl(someFacets(10));
  std::string nan = whole;
  stl_test::putFloat(nan, 84 + 12, std::numeric_limits<float>::quiet_NaN());
  std::string huge = whole;
  huge[83] = char(0x40);
  const std::string text(kAscii);
  const std::pair<std::string, std::string> cases[] = {
      {"truncated-binary.stl", whole.substr(0, 300)},
      {"truncated-ascii.stl", text.substr(0, text.find("endloop"))},
      {"garbage.stl", "\x01\x02 this is not a mesh \xff\xfe"},
      {"huge-count.stl", huge},
      {"nan.stl", nan},
  };
  for (const auto& [name, content] : cases) {
    hes_test::TempDir dir;
    hes_test::writeText(dir / name, content);
    const Conversion c = convert(dir, name);
    EXPECT_NE(c.command.exitCode, 0) << name;
    EXPECT_TRUE(contains(c.command.err, name)) << name << ": " << c.command.err;
    EXPECT_FALSE(c.outputExists) << name;
    EXPECT_TRUE(c.leftovers.empty()) << name << " left " << c.leftovers.front();
  }
  // Missing file, and a folder where a file should be.
  hes_test::TempDir dir;
  Conversion c = convert(dir, "missing.stl");
  EXPECT_NE(c.command.exitCode, 0);
  EXPECT_TRUE(contains(c.command.err, "missing.stl")) << c.command.err;
  EXPECT_FALSE(c.outputExists);
  fs::create_directory(dir / "folder.stl");
  c = convert(dir, "folder.stl");
  EXPECT_NE(c.command.exitCode, 0);
  EXPECT_TRUE(contains(c.command.err, "folder.stl")) << c.command.err;
  EXPECT_FALSE(c.outputExists);
}

TEST(StlBadInput, HesConvConvertsAGoodFile) {
  hes_test::TempDir dir;
  hes_test::writeText(dir / "good.stl", binaryStl(someFacets(3), "solid but binary"));
  const Conversion c = convert(dir, "good.stl", {"-O", "stl.ascii=true"});
  ASSERT_EQ(c.command.exitCode, 0) << c.command.err;
  ASSERT_TRUE(c.outputExists);
  EXPECT_EQ(hes_test::readText(dir / "out.stl").rfind("solid ", 0), 0u);
  EXPECT_EQ(c.leftovers, std::vector<std::string>{"out.stl"});
}
