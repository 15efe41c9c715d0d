#include <gtest/gtest.h>

#include <chrono>
#include <regex>

#include "OsgtReader.h"
#include "OsgtReaderWriter.h"
#include "OsgtTestScene.h"
#include "OsgtTestText.h"
#include "OsgtWriter.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"

namespace {

using hes_test::osgtText;
using hes_test::readOsgtText;
using hes_test::triangleGeometry;

// Expects an error at `line` whose message holds `text`, with the file named.
void expectError(const sg::NodeResult& result, std::uint32_t line, const std::string& text) {
  ASSERT_EQ(result.status(), sg::ReadStatus::Error) << "read succeeded";
  EXPECT_EQ(result.error().file, "test.osgt");
  EXPECT_EQ(result.error().line, line) << result.message();
  EXPECT_GT(result.error().column, 0u);
  EXPECT_NE(result.error().message.find(text), std::string::npos) << result.message();
  EXPECT_EQ(result.message().rfind("test.osgt:" + std::to_string(line) + ":", 0), 0u)
      << result.message();
}

TEST(OsgtBadInput, MissingHeader) {
  expectError(readOsgtText("osg::Group {\n  UniqueID 1\n}\n"), 1, "#Ascii Scene");
  expectError(readOsgtText(""), 1, "#Ascii Scene");
  expectError(readOsgtText("#Ascii Object\n#Version 161\n"), 1, "#Ascii Scene");
}

TEST(OsgtBadInput, GeneratorWithOneTokenSwallowsTheRootAndIsRefused) {
  // With one token after #Generator the class name would be taken as the second; OpenSceneGraph
  // then fails too.
  expectError(readOsgtText("#Ascii Scene\n#Version 161\n#Generator HES\nosg::Group {\n}\n"), 4,
              "class name");
}

TEST(OsgtBadInput, Garbage) {
  std::string bytes = "#Ascii Scene\n#Version 161\n#Generator a b\n";
  for (int i = 0; i < 256; ++i)
    bytes += char(i * 37 % 256);
  sg::NodeResult result = readOsgtText(bytes);
  EXPECT_EQ(result.status(), sg::ReadStatus::Error);
  EXPECT_EQ(readOsgtText("\x7f"
                         "ELF\x02\x01\x01")
                .status(),
            sg::ReadStatus::Error);
}

TEST(OsgtBadInput, EveryTruncationIsAnErrorWithALine) {
  auto text = hes::osgt::formatOsgt(*hes_test::makeOsgtTestScene(), {});
  ASSERT_TRUE(std::holds_alternative<std::string>(text));
  const std::string& whole = std::get<std::string>(text);
  const std::size_t last = whole.rfind('}');
  for (std::size_t cut = 0; cut <= last; cut += 13) {
    sg::NodeResult result = readOsgtText(whole.substr(0, cut));
    ASSERT_EQ(result.status(), sg::ReadStatus::Error) << "cut at " << cut;
    ASSERT_GT(result.error().line, 0u) << result.message();
  }
  EXPECT_EQ(readOsgtText(whole.substr(0, last)).status(), sg::ReadStatus::Error);
  EXPECT_TRUE(readOsgtText(whole.substr(0, last + 1)).ok());
}

TEST(OsgtBadInput, UnbalancedBraces) {
  expectError(readOsgtText(osgtText("osg::Group {\n  UniqueID 1\n}\n}\n")), 8, "unbalanced");
  expectError(readOsgtText(osgtText("osg::Group {\n  UniqueID 1\n  Children 1 {\n")), 8,
              "braces are unbalanced");
  expectError(readOsgtText(osgtText("osgFoo::Bar {\n  X {\n")), 7, "unbalanced braces");
}

TEST(OsgtBadInput, BadNumber) {
  expectError(readOsgtText(triangleGeometry("osg::DrawArrays { UniqueID 3 Mode TRIANGLES Count 3 }",
                                            "0 0 0\n1 0 0\n0 1x 0")),
              17, "bad number '1x'");
  expectError(readOsgtText(triangleGeometry("osg::DrawArrays { UniqueID 3 Count three }")), 8,
              "bad integer 'three'");
}

TEST(OsgtBadInput, NanCoordinate) {
  sg::NodeResult result = readOsgtText(
      triangleGeometry("osg::DrawArrays { UniqueID 3 Count 3 }", "0 0 0\nnan 0 0\n0 1 0"));
  expectError(result, 16, "non-finite number 'nan'");
  expectError(readOsgtText(triangleGeometry("", "0 0 0\n1 inf 0\n0 1 0")), 16, "non-finite");
  expectError(readOsgtText(triangleGeometry("", "0 0 0\n1 1e39 0\n0 1 0")), 16, "float");
}

TEST(OsgtBadInput, CountLargerThanTheFileIsRefusedBeforeAllocating) {
  const std::string text = osgtText(R"(osg::Geometry {
  UniqueID 1
  VertexArray TRUE {
    osg::Vec3Array {
      UniqueID 2
      vector 1000000000 {
        0 0 0
        1 1 1
      }
    }
  }
})");
  const auto start = std::chrono::steady_clock::now();
  sg::NodeResult result = readOsgtText(text);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  expectError(result, 10, "1000000000");
  expectError(readOsgtText(triangleGeometry(
                  "osg::DrawElementsUInt { UniqueID 3 vector 4000000000 { 0 1 2 } }")),
              8, "4000000000");
  expectError(readOsgtText(osgtText("osg::Group {\n UniqueID 1\n Children 99999999999 {\n }\n}\n")),
              7, "99999999999");
}

TEST(OsgtBadInput, FewerElementsThanDeclared) {
  expectError(
      readOsgtText(triangleGeometry("osg::DrawElementsUInt { UniqueID 3 vector 4 { 0 1 2 } }")), 8,
      "declares 4 elements but has 3");
}

TEST(OsgtBadInput, NegativeCount) {
  expectError(
      readOsgtText(triangleGeometry("osg::DrawElementsUInt { UniqueID 3 vector -3 { 0 1 2 } }")), 8,
      "negative count");
  expectError(readOsgtText(triangleGeometry("osg::DrawArrays { UniqueID 3 Count -3 }")), 8,
              "out of range");
}

TEST(OsgtBadInput, IndexOutOfRangeIsNamed) {
  expectError(readOsgtText(triangleGeometry("osg::DrawElementsUShort { UniqueID 3 Mode TRIANGLES\n"
                                            "vector 3 { 0 1 7 } }")),
              8, "index 7");
  expectError(readOsgtText(triangleGeometry("osg::DrawArrays { UniqueID 3 First 2 Count 3 }")), 8,
              "out of range");
  expectError(
      readOsgtText(triangleGeometry("osg::DrawElementsUByte { UniqueID 3 vector 1 { 300 } }")), 8,
      "'300'");
}

TEST(OsgtBadInput, UnterminatedString) {
  expectError(readOsgtText(osgtText("osg::Group {\n  UniqueID 1\n  Name \"never closed\n}\n")), 7,
              "unterminated");
}

TEST(OsgtBadInput, SelfReferenceIsRefused) {
  expectError(readOsgtText(osgtText("osg::Group {\n UniqueID 1\n Children 1 {\n"
                                    "  osg::Group { UniqueID 1 }\n }\n}\n")),
              8, "contains it");
}

TEST(OsgtBadInput, DeepNestingIsRefusedWithoutExhaustingTheStack) {
  std::string body;
  const int depth = 100000;
  for (int i = 0; i < depth; ++i)
    body += "osg::Group { Children 1 {\n";
  sg::NodeResult result = readOsgtText(osgtText(body));
  ASSERT_EQ(result.status(), sg::ReadStatus::Error);
  EXPECT_NE(result.message().find("nested"), std::string::npos) << result.message();
}

TEST(OsgtBadInput, UnreadablePathsNameTheFile) {
  hes::osgt::OsgtReaderWriter rw;
  hes_test::TempDir dir;
  std::filesystem::create_directory(dir / "folder.osgt");
  sg::NodeResult result = rw.readNode(dir / "folder.osgt", {});
  EXPECT_EQ(result.status(), sg::ReadStatus::Error);
  EXPECT_NE(result.message().find("folder.osgt"), std::string::npos) << result.message();
  EXPECT_EQ(rw.readNode(dir / "missing.osgt", {}).status(), sg::ReadStatus::NotFound);
}

// Through the command: a non-zero exit, file:line:column in the message, no output left behind.
struct BadFile {
  const char* name;
  std::string text;
};
void PrintTo(const BadFile& file, std::ostream* os) {
  *os << file.name;
}

class OsgtBadInputConv : public ::testing::TestWithParam<BadFile> {};

TEST_P(OsgtBadInputConv, FailsCleanly) {
  hes_test::TempDir dir;
  const auto in = dir / "bad.osgt";
  hes_test::writeText(in, GetParam().text);
  const std::regex located(
      ".*" + std::regex_replace(in.string(), std::regex("[.]"), "[.]") + ":[0-9]+:[0-9]+: .*",
      std::regex::extended);
  for (const char* out : {"out.osgt", "out.ply", "out.stl"}) {
    hes_test::CommandResult r = hes_test::run((hes_test::binDir() / "hes-conv").string(),
                                              {in.string(), (dir / out).string()});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_TRUE(std::regex_search(r.err, located)) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / out)) << out;
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, OsgtBadInputConv,
    ::testing::Values(
        BadFile{"missing_header", "osg::Group {\n}\n"},
        BadFile{"truncated", osgtText("osg::Group {\n  UniqueID 1\n  Children 1 {\n")},
        BadFile{"nan", triangleGeometry("", "0 0 0\nnan 0 0\n0 1 0")},
        BadFile{"index",
                triangleGeometry("osg::DrawElementsUInt { UniqueID 3 vector 3 { 0 1 9 } }")},
        BadFile{"huge_count",
                triangleGeometry("osg::DrawElementsUInt { UniqueID 3 vector 999999999 { 0 } }")}),
    [](const auto& param) { return std::string(param.param.name); });

TEST(OsgtBadInput, HesConvNamesAMissingInput) {
  hes_test::TempDir dir;
  hes_test::CommandResult r =
      hes_test::run((hes_test::binDir() / "hes-conv").string(),
                    {(dir / "absent.osgt").string(), (dir / "o.osgt").string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("absent.osgt"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "o.osgt"));
}

}  // namespace
