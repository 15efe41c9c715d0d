#include <gtest/gtest.h>

#include <filesystem>

#include "StlReader.h"
#include "StlTestFiles.h"
#include "hes_test/SceneCompare.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/FileIO.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/Transform.h"

namespace fs = std::filesystem;

namespace {

sg::ref_ptr<sg::Node> readBack(const fs::path& file) {
  auto bytes = sg::readFileBytes(file);
  EXPECT_TRUE(std::holds_alternative<std::string>(bytes));
  if (!std::holds_alternative<std::string>(bytes)) return {};
  sg::NodeResult r = hes::stl::readStl(std::get<std::string>(bytes), file.string(), {});
  EXPECT_TRUE(r.ok()) << r.message();
  return r.object();
}

sg::ref_ptr<sg::Node> readLiver() {
  auto bytes = sg::readFileBytes(stl_test::liverStl());
  EXPECT_TRUE(std::holds_alternative<std::string>(bytes));
  if (!std::holds_alternative<std::string>(bytes)) return {};
  sg::NodeResult r = hes::stl::readStl(std::get<std::string>(bytes), "liver", {});
  EXPECT_TRUE(r.ok()) << r.message();
  return r.object();
}

sg::Options ascii() {
  sg::Options o;
  o.set("stl.ascii", "true");
  return o;
}

// A scene that exercises what the writer must flatten: a transform, an indexed strip, a quad
// set, and a lines array set that has no triangles.
sg::ref_ptr<sg::Group> mixedScene() {
  auto geometry = sg::Geometry::create();
  geometry->name = "mixed";
  geometry->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  geometry->primitives.push_back(
      sg::PrimitiveSet::elements(sg::PrimitiveMode::TriangleStrip, {0, 1, 2, 3}));
  geometry->primitives.push_back(
      sg::PrimitiveSet::elements(sg::PrimitiveMode::Quads, {0, 1, 3, 2}));
  geometry->primitives.push_back(sg::PrimitiveSet::arrays(sg::PrimitiveMode::Lines, 0, 4));
  auto transform = sg::Transform::create();
  transform->matrix = glm::dmat4(1.0);
  transform->matrix[3] = glm::dvec4(10, 20, 30, 1);  // a translation
  transform->addChild(geometry);
  auto root = sg::Group::create();
  root->addChild(transform);
  return root;
}

void expectSameTriangles(const sg::ref_ptr<sg::Node>& a, const sg::ref_ptr<sg::Node>& b) {
  const auto ta = stl_test::trianglesOf(a);
  const auto tb = stl_test::trianglesOf(b);
  ASSERT_EQ(ta.size(), tb.size());
  for (std::size_t i = 0; i < ta.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(ta[i][k], tb[i][k]) << "triangle " << i << " corner " << k;
}

}  // namespace

TEST(StlWriter, BinaryAppliesTransformsAndSplitsEveryPrimitiveMode) {
  hes_test::TempDir dir;
  const fs::path file = dir / "mixed.stl";
  sg::WriteResult w = hes::stl::writeStl(*mixedScene(), file, {});
  ASSERT_TRUE(w.ok()) << w.message();
  EXPECT_EQ(fs::file_size(file), 84u + 4u * 50u);  // strip 2 + quad 2, no lines
  EXPECT_NE(hes_test::readText(file).substr(0, 5), "solid");
  auto back = readBack(file);
  const auto triangles = stl_test::trianglesOf(back);
  ASSERT_EQ(triangles.size(), 4u);
  // The strip's second triangle is wound (1,3,2) so that it faces the same way as the first.
  EXPECT_EQ(triangles[0][1], glm::vec3(11, 20, 30));
  EXPECT_EQ(triangles[1][0], glm::vec3(11, 20, 30));
  EXPECT_EQ(triangles[1][1], glm::vec3(11, 21, 30));
  EXPECT_EQ(triangles[3][2], glm::vec3(10, 21, 30));
  // Facet normals are computed: all four face +z.
  for (const auto& g : hes_test::collectGeometries(back))
    for (const auto& n : g->normals)
      EXPECT_NEAR(n.z, 1.0f, 1e-6f);
}

TEST(StlWriter, AsciiWritesOneSolidPerGeometry) {
  hes_test::TempDir dir;
  const fs::path file = dir / "mixed.stl";
  ASSERT_TRUE(hes::stl::writeStl(*mixedScene(), file, ascii()).ok());
  const std::string text = hes_test::readText(file);
  EXPECT_EQ(text.rfind("solid mixed\n", 0), 0u) << text.substr(0, 40);
  EXPECT_NE(text.find("endsolid mixed"), std::string::npos);
  auto back = readBack(file);
  auto geometries = hes_test::collectGeometries(back);
  ASSERT_EQ(geometries.size(), 1u);
  EXPECT_EQ(geometries[0]->name, "mixed");
  EXPECT_EQ(geometries[0]->triangleCount(), 4u);
}

TEST(StlWriter, BinaryRoundTripOfTheLiverIsExact) {
  auto liver = readLiver();
  ASSERT_TRUE(liver);
  hes_test::TempDir dir;
  ASSERT_TRUE(hes::stl::writeStl(*liver, dir / "liver.stl", {}).ok());
  auto back = readBack(dir / "liver.stl");
  expectSameTriangles(liver, back);
  // The normals were recomputed from the corners; they agree with the file's own (VTK's).
  const auto& original = hes_test::collectGeometries(liver)[0]->normals;
  const auto& recomputed = hes_test::collectGeometries(back)[0]->normals;
  ASSERT_EQ(original.size(), recomputed.size());
  for (std::size_t i = 0; i < original.size(); ++i)
    ASSERT_NEAR(glm::dot(original[i], recomputed[i]), 1.0f, 1e-4f) << "vertex " << i;
}

TEST(StlWriter, AsciiRoundTripOfTheLiverIsExact) {
  auto liver = readLiver();
  ASSERT_TRUE(liver);
  hes_test::TempDir dir;
  ASSERT_TRUE(hes::stl::writeStl(*liver, dir / "liver.stl", ascii()).ok());
  auto back = readBack(dir / "liver.stl");
  expectSameTriangles(liver, back);
  // And back to binary again: still the same corners.
  ASSERT_TRUE(hes::stl::writeStl(*back, dir / "again.stl", {}).ok());
  expectSameTriangles(liver, readBack(dir / "again.stl"));
}

TEST(StlWriter, AsciiRoundTripKeepsSolidsAndExactFloats) {
  const std::string text =
      "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0.1 0.2 0.3\nvertex 1e-7 -3.4028e38 7\n"
      "vertex 123456.789 0 1\nendloop\nendfacet\nendsolid a\n"
      "solid b\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid b\n";
  sg::NodeResult first = hes::stl::readStl(text, "a.stl", {});
  ASSERT_TRUE(first.ok()) << first.message();
  hes_test::TempDir dir;
  ASSERT_TRUE(hes::stl::writeStl(*first.object(), dir / "out.stl", ascii()).ok());
  auto back = readBack(dir / "out.stl");
  expectSameTriangles(first.object(), back);
  auto geometries = hes_test::collectGeometries(back);
  ASSERT_EQ(geometries.size(), 2u);
  EXPECT_EQ(geometries[0]->name, "a");
  EXPECT_EQ(geometries[1]->name, "b");
}

TEST(StlWriter, RefusesAnIndexPastTheVertices) {
  auto geometry = sg::Geometry::create();
  geometry->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  geometry->primitives.push_back(
      sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {0, 1, 7}));
  hes_test::TempDir dir;
  sg::WriteResult w = hes::stl::writeStl(*geometry, dir / "bad.stl", {});
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.message().find("index"), std::string::npos) << w.message();
  EXPECT_NE(w.message().find("bad.stl"), std::string::npos) << w.message();
}

TEST(StlWriter, ThroughTheRegistryLeavesOnlyTheFinalFile) {
  sg::Registry registry;
  hes_test::TempDir dir;
  sg::WriteResult w = registry.writeNode(*mixedScene(), dir / "out.stl");
  ASSERT_TRUE(w.ok()) << w.message();
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path()))
    names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"out.stl"});
}
