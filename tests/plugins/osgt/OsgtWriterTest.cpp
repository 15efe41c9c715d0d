#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

#include "OsgtReader.h"
#include "OsgtTestScene.h"
#include "OsgtWriter.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/Transform.h"
#include "sg/state/StateSet.h"

namespace {

std::string format(const sg::Node& node, const sg::Options& options = {}) {
  auto text = hes::osgt::formatOsgt(node, options);
  if (auto* error = std::get_if<sg::Diagnostic>(&text)) {
    ADD_FAILURE() << error->format();
    return {};
  }
  return std::get<std::string>(text);
}

sg::ref_ptr<sg::Geometry> triangle() {
  auto g = sg::Geometry::create();
  g->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  g->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {0, 1, 2}));
  g->dirty();
  return g;
}

TEST(OsgtWriter, HeaderIsWhatOpenSceneGraphExpects) {
  const std::string text = format(*sg::Group::create());
  // #Generator must be followed by exactly two tokens, or OpenSceneGraph swallows the root class.
  EXPECT_EQ(text.rfind("#Ascii Scene\n#Version 161\n#Generator HES ", 0), 0u) << text;
  const std::size_t generator = text.find("#Generator");
  const std::string line = text.substr(generator, text.find('\n', generator) - generator);
  EXPECT_EQ(std::count(line.begin(), line.end(), ' '), 2) << line;
  EXPECT_NE(text.find("\nosg::Group {\n  UniqueID 1\n}\n"), std::string::npos) << text;
}

TEST(OsgtWriter, PrimitiveSetListComesBeforeTheVertexArray) {
  const std::string text = format(*triangle());
  const std::size_t primitives = text.find("PrimitiveSetList");
  const std::size_t vertices = text.find("VertexArray");
  ASSERT_NE(primitives, std::string::npos);
  ASSERT_NE(vertices, std::string::npos);
  EXPECT_LT(primitives, vertices);
}

TEST(OsgtWriter, OutputIsDeterministic) {
  EXPECT_EQ(format(*hes_test::makeOsgtTestScene()), format(*hes_test::makeOsgtTestScene()));
}

TEST(OsgtWriter, FloatsAndDoublesReadBackExactly) {
  auto transform = sg::Transform::create();
  transform->matrix = glm::rotate(glm::dmat4(1.0), 0.1 + 0.2, glm::dvec3(0.3, 0.7, 0.1));
  transform->matrix[3] = glm::dvec4(1.0 / 3.0, -1e-300, 12345678.901234567, 1.0);
  auto g = triangle();
  g->vertices = {{0.1f, 1.0f / 3.0f, 16777217.0f},
                 {std::numeric_limits<float>::max(), std::numeric_limits<float>::min(), -0.0f},
                 {std::nextafter(1.0f, 2.0f), 1e-7f, 123.456f}};
  g->dirty();
  transform->addChild(g);
  sg::NodeResult back = hes::osgt::readOsgt(format(*transform), "x.osgt", {});
  ASSERT_TRUE(back.ok()) << back.message();
  const auto& t = dynamic_cast<const sg::Transform&>(*back.object());
  EXPECT_EQ(t.matrix, transform->matrix);
  EXPECT_EQ(dynamic_cast<const sg::Geometry&>(*t.children[0]).vertices, g->vertices);
}

TEST(OsgtWriter, LargeIndicesUseDrawElementsUInt) {
  auto g = sg::Geometry::create();
  g->vertices.assign(70000, glm::vec3(0));
  g->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {0, 1, 69999}));
  g->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {0, 1, 2}));
  g->dirty();
  const std::string text = format(*g);
  EXPECT_NE(text.find("osg::DrawElementsUInt"), std::string::npos);
  EXPECT_NE(text.find("osg::DrawElementsUShort"), std::string::npos);
  sg::NodeResult back = hes::osgt::readOsgt(text, "x.osgt", {});
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(dynamic_cast<const sg::Geometry&>(*back.object()).primitives[0].indices[2], 69999u);
}

TEST(OsgtWriter, NonFiniteVertexIsRefusedNamingTheGeometry) {
  auto g = triangle();
  g->name = "broken";
  g->vertices[1].y = std::numeric_limits<float>::quiet_NaN();
  hes_test::TempDir dir;
  sg::WriteResult written = hes::osgt::writeOsgt(*g, dir / "x.osgt", {});
  EXPECT_FALSE(written.ok());
  EXPECT_NE(written.message().find("broken"), std::string::npos) << written.message();
  EXPECT_NE(written.message().find("vertex 1"), std::string::npos) << written.message();
  EXPECT_FALSE(std::filesystem::exists(dir / "x.osgt"));
}

TEST(OsgtWriter, IndexPastTheVerticesIsRefused) {
  auto g = triangle();
  g->primitives[0].indices[2] = 3;
  auto text = hes::osgt::formatOsgt(*g, {});
  ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(text));
  EXPECT_NE(std::get<sg::Diagnostic>(text).message.find("vertex 3"), std::string::npos);
}

TEST(OsgtWriter, CycleIsRefused) {
  auto a = sg::Group::create();
  auto b = sg::Group::create();
  a->addChild(b);
  b->addChild(a);
  auto text = hes::osgt::formatOsgt(*a, {});
  EXPECT_TRUE(std::holds_alternative<sg::Diagnostic>(text));
  b->children.clear();  // break the cycle so both can be freed
}

TEST(OsgtWriter, ImagesAreOnlyReferencedUnlessAskedToBeWritten) {
  auto node = triangle();
  auto image = sg::Image::create(2, 2, 3, sg::PixelType::UInt8);
  image->fileName = "texture.png";
  sg::Texture texture;
  texture.image = image;
  node->getOrCreateStateSet().textures[0] = texture;
  hes_test::TempDir dir;
  ASSERT_TRUE(hes::osgt::writeOsgt(*node, dir / "a.osgt", {}).ok());
  EXPECT_TRUE(std::filesystem::exists(dir / "a.osgt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "texture.png"));
  EXPECT_NE(hes_test::readText(dir / "a.osgt").find("FileName \"texture.png\""), std::string::npos);

  if (!sg::Registry::instance().findReaderWriter("png", true, true))
    GTEST_SKIP() << "no plugin writes .png images in this build";
  sg::Options options;
  options.set("osgt.writeImages", "true");
  ASSERT_TRUE(hes::osgt::writeOsgt(*node, dir / "b.osgt", options).ok());
  EXPECT_TRUE(std::filesystem::exists(dir / "texture.png"));
  // Read back, the texture has its pixels again.
  sg::NodeResult back = sg::Registry::instance().readNode(dir / "b.osgt");
  ASSERT_TRUE(back.ok()) << back.message();
  const sg::Texture& t = back.object()->stateSet->textures.at(0);
  ASSERT_TRUE(t.image);
  EXPECT_EQ(t.image->width, 2);
  EXPECT_EQ(t.image->fileName, "texture.png");
}

TEST(OsgtWriter, WriteToAnUnwritablePathFailsNamingIt) {
  sg::WriteResult written = hes::osgt::writeOsgt(*triangle(), "/nonexistent-folder/sub/x.osgt", {});
  EXPECT_FALSE(written.ok());
  EXPECT_NE(written.message().find("/nonexistent-folder/sub/x.osgt"), std::string::npos);
}

}  // namespace
