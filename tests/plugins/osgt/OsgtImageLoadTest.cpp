// The OSGT reader decodes the image files a scene names on other threads while it parses on:
// every image must end up with its pixels, shared images stay shared, and what a failed image
// reports is the same, in the same place among the warnings, as when images loaded one by one.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "OsgtReader.h"
#include "OsgtTestText.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Group.h"
#include "sg/state/Image.h"
#include "sg/state/StateSet.h"

namespace fs = std::filesystem;

namespace {

// One child per entry: an osg::Node whose state set holds an osg::Material (skipped with a
// warning) and a texture whose image is `file`; "#N" instead reuses the image of child N.
std::string sceneText(const std::vector<std::string>& files) {
  std::string body =
      "osg::Group {\n  UniqueID 1\n  Children " + std::to_string(files.size()) + " {\n";
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::size_t id = 10 * (i + 1);
    const std::string image = files[i].front() == '#'
                                  ? "ClassName osg::Image\n UniqueID " +
                                        std::to_string(10 * std::stoul(files[i].substr(1)) + 4)
                                  : "ClassName osg::Image\n UniqueID " + std::to_string(id + 4) +
                                        "\n FileName \"" + files[i] + "\"\n WriteHint 0 2";
    body += "osg::Node {\n UniqueID " + std::to_string(id) + "\n StateSet TRUE {\n" +
            "osg::StateSet {\n UniqueID " + std::to_string(id + 1) + "\n" +
            "AttributeList 1 {\n osg::Material {\n UniqueID " + std::to_string(id + 2) +
            "\n }\n Value OFF\n }\n" + "TextureAttributeList 1 {\n Data 1 {\n" +
            "osg::Texture2D {\n UniqueID " + std::to_string(id + 3) + "\n Image TRUE {\n" + image +
            "\n }\n }\n Value OFF\n }\n }\n }\n }\n }\n";
  }
  return hes_test::osgtText(body + "  }\n}\n");
}

sg::ref_ptr<sg::Image> noise(int width, int height, unsigned seed) {
  auto image = sg::Image::create(width, height, 3, sg::PixelType::UInt8);
  unsigned v = seed;
  for (auto& b : image->data) {
    v = v * 1664525u + 1013904223u;
    b = std::uint8_t(v >> 24);
  }
  return image;
}

const sg::Image* imageOf(const sg::Node& root, std::size_t child) {
  const auto& group = dynamic_cast<const sg::Group&>(root);
  return group.children.at(child)->stateSet->textures.at(0).image.get();
}

}  // namespace

TEST(OsgtImageLoad, EveryImageGetsItsPixelsAndSharedOnesStayShared) {
  hes_test::TempDir dir;
  std::vector<std::string> files;
  std::vector<sg::ref_ptr<sg::Image>> written;
  // More images than cores, so that some wait for a free decode slot.
  for (int i = 0; i < 12; ++i) {
    files.push_back("tex" + std::to_string(i) + ".png");
    written.push_back(noise(31 + i, 17, unsigned(i)));
    ASSERT_TRUE(sg::Registry::instance().writeImage(*written.back(), dir / files.back()).ok());
  }
  files.push_back("#1");  // the first child's image again
  const std::string text = sceneText(files);
  sg::NodeResult result = hes::osgt::readOsgt(text, (dir / "scene.osgt").string(), {});
  ASSERT_TRUE(result.ok()) << result.message();
  for (std::size_t i = 0; i < written.size(); ++i) {
    SCOPED_TRACE(files[i]);
    const sg::Image* image = imageOf(*result.object(), i);
    ASSERT_TRUE(image);
    EXPECT_EQ(image->fileName, files[i]);  // as the scene names it, not the resolved path
    EXPECT_EQ(image->width, written[i]->width);
    EXPECT_EQ(image->channels, 3);
    EXPECT_EQ(image->data, written[i]->data);
  }
  EXPECT_EQ(imageOf(*result.object(), 12), imageOf(*result.object(), 0));
  // Only the osg::Material warnings: every image loaded.
  EXPECT_EQ(result.warnings.size(), written.size() + 1);
}

TEST(OsgtImageLoad, FailuresAreReportedInFileOrderWithTheSameMessage) {
  hes_test::TempDir dir;
  ASSERT_TRUE(sg::Registry::instance().writeImage(*noise(8, 8, 1), dir / "good.png").ok());
  hes_test::writeText(dir / "broken.png", std::string("\x89PNG\r\n\x1a\n", 8) + "nonsense");
  hes_test::writeText(dir / "other.png", "not a png at all");
  const std::vector<std::string> files = {"good.png", "broken.png", "good.png", "missing.png",
                                          "other.png"};
  const std::string text = sceneText(files);
  sg::NodeResult result = hes::osgt::readOsgt(text, (dir / "scene.osgt").string(), {});
  ASSERT_TRUE(result.ok()) << result.message();

  // As a reader that loads each image where it stands would report: five material warnings,
  // each followed by its image's, in the order of the file.
  std::vector<std::string> expected;
  for (const std::string& file : files) {
    expected.push_back("osg::Material");
    const fs::path path = dir / file;
    if (file == "missing.png") {
      expected.push_back("image file " + path.string() +
                         " not found; the texture keeps only its file name");
    } else if (file != "good.png") {
      expected.push_back("cannot load image " + path.string() + ": " +
                         sg::Registry::instance().readImage(path).message() +
                         "; the texture keeps only its file name");
    }
  }
  ASSERT_EQ(result.warnings.size(), expected.size());
  std::uint32_t line = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(i);
    const sg::Diagnostic& w = result.warnings[i];
    if (expected[i] == "osg::Material")
      EXPECT_NE(w.message.find("osg::Material"), std::string::npos) << w.message;
    else
      EXPECT_EQ(w.message, expected[i]);
    EXPECT_GE(w.line, line) << "warnings out of file order";
    line = w.line;
  }
  EXPECT_FALSE(imageOf(*result.object(), 0)->empty());
  EXPECT_TRUE(imageOf(*result.object(), 1)->empty());
  EXPECT_EQ(imageOf(*result.object(), 1)->fileName, "broken.png");
  EXPECT_FALSE(imageOf(*result.object(), 2)->empty());
}

// A parse that fails after images were started must wait for them and report the parse error.
TEST(OsgtImageLoad, ParseErrorAfterImagesStarted) {
  hes_test::TempDir dir;
  ASSERT_TRUE(sg::Registry::instance().writeImage(*noise(64, 64, 3), dir / "a.png").ok());
  std::string text = sceneText({"a.png", "a.png"});
  text.resize(text.size() - 8);  // cut the closing braces
  sg::NodeResult result = hes::osgt::readOsgt(text, (dir / "scene.osgt").string(), {});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.message().find("scene.osgt"), std::string::npos) << result.message();
}
