#include <gtest/gtest.h>

#include <filesystem>

#include "StlReader.h"
#include "StlTestFiles.h"
#include "hes_test/SceneCompare.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/FileIO.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Group.h"
#include "sg/visitors/ComputeBoundsVisitor.h"

using stl_test::binaryStl;
using stl_test::Facet;

namespace {

const char* kTwoFacets =
    "solid test\n"
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 0 0 0\n"
    "      vertex 1 0 0\n"
    "      vertex 0 1 0\n"
    "    endloop\n"
    "  endfacet\n"
    "  facet normal 0 0 0\n"
    "    outer loop\n"
    "      vertex 0 0 0\n"
    "      vertex 0 1 0\n"
    "      vertex 0 0 1\n"
    "    endloop\n"
    "  endfacet\n"
    "endsolid test\n";

sg::ref_ptr<sg::Node> read(std::string_view bytes, const sg::Options& options = {}) {
  sg::NodeResult r = hes::stl::readStl(bytes, "mem.stl", options);
  EXPECT_TRUE(r.ok()) << r.message();
  return r.object();
}

}  // namespace

// The layout osgconv 3.6.5 makes of an STL: three vertices per facet, the facet normal per vertex,
// one geometry per solid named after it, under a group.
TEST(StlReader, AsciiGivesThreeVerticesPerFacetWithFacetNormals) {
  auto root = read(kTwoFacets);
  ASSERT_TRUE(root);
  auto* group = dynamic_cast<sg::Group*>(root.get());
  ASSERT_NE(group, nullptr);
  auto geometries = hes_test::collectGeometries(root);
  ASSERT_EQ(geometries.size(), 1u);
  const sg::Geometry& g = *geometries[0];
  EXPECT_EQ(g.name, "test");
  ASSERT_EQ(g.vertices.size(), 6u);
  ASSERT_EQ(g.normals.size(), 6u);
  EXPECT_EQ(g.normalBinding, sg::Binding::PerVertex);
  ASSERT_EQ(g.primitives.size(), 1u);
  EXPECT_EQ(g.primitives[0].mode, sg::PrimitiveMode::Triangles);
  EXPECT_FALSE(g.primitives[0].indexed());
  EXPECT_EQ(g.primitives[0].count, 6u);
  EXPECT_EQ(g.vertices[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(g.vertices[5], glm::vec3(0, 0, 1));
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(g.normals[i], glm::vec3(0, 0, 1));
  // The zero normal of the second facet is replaced by the triangle's: (0,1,0)x(0,0,1) = +x.
  for (int i = 3; i < 6; ++i) {
    EXPECT_NEAR(g.normals[i].x, 1.0f, 1e-6f);
    EXPECT_NEAR(g.normals[i].y, 0.0f, 1e-6f);
    EXPECT_NEAR(g.normals[i].z, 0.0f, 1e-6f);
  }
  EXPECT_TRUE(g.validate().empty()) << g.validate();
}

TEST(StlReader, AsciiSeveralSolidsBecomeSeveralGeometries) {
  const std::string text =
      "solid first part\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
      "vertex 0 1 0\nendloop\nendfacet\nendsolid first part\n"
      "solid second\nfacet normal 0 0 1\nouter loop\nvertex 0 0 1\nvertex 1 0 1\n"
      "vertex 0 1 1\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 2\n"
      "vertex 1 0 2\nvertex 0 1 2\nendloop\nendfacet\nendsolid second\n";
  auto geometries = hes_test::collectGeometries(read(text));
  ASSERT_EQ(geometries.size(), 2u);
  EXPECT_EQ(geometries[0]->name, "first part");
  EXPECT_EQ(geometries[0]->triangleCount(), 1u);
  EXPECT_EQ(geometries[1]->name, "second");
  EXPECT_EQ(geometries[1]->triangleCount(), 2u);
}

TEST(StlReader, AsciiAcceptsUpperCaseMissingNormalAndPolygonLoops) {
  const std::string text =
      "SOLID\r\nFACET\r\nOUTER LOOP\r\nVERTEX 0 0 0\r\nVERTEX 2 0 0\r\nVERTEX 2 2 0\r\n"
      "VERTEX 0 2 0\r\nENDLOOP\r\nENDFACET\r\nENDSOLID\r\n";
  auto geometries = hes_test::collectGeometries(read(text));
  ASSERT_EQ(geometries.size(), 1u);
  const sg::Geometry& g = *geometries[0];
  EXPECT_EQ(g.triangleCount(), 2u);  // the quad loop as a fan
  ASSERT_EQ(g.normals.size(), 6u);
  for (const auto& n : g.normals)
    EXPECT_EQ(n, glm::vec3(0, 0, 1));
  EXPECT_EQ(g.vertices[3], glm::vec3(0, 0, 0));
  EXPECT_EQ(g.vertices[5], glm::vec3(0, 2, 0));
}

TEST(StlReader, AsciiOnOneLine) {
  const std::string text =
      "solid one line facet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 1 0 "
      "endloop endfacet endsolid one line solid two endsolid";
  auto geometries = hes_test::collectGeometries(read(text));
  ASSERT_EQ(geometries.size(), 1u);  // the empty second solid makes no geometry
  EXPECT_EQ(geometries[0]->name, "one line");
  EXPECT_EQ(geometries[0]->triangleCount(), 1u);
}

TEST(StlReader, BinaryReadsFacetsAndIgnoresTheColourAttribute) {
  std::vector<Facet> facets{
      {{0, 0, 1}, {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}, 0x8000 | 0x1f},
      {{0, 0, 0}, {{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}}}, 0},  // zero normal: computed, +y
  };
  auto geometries = hes_test::collectGeometries(read(binaryStl(facets, "made by a test")));
  ASSERT_EQ(geometries.size(), 1u);
  const sg::Geometry& g = *geometries[0];
  ASSERT_EQ(g.vertices.size(), 6u);
  EXPECT_EQ(g.vertices[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(g.vertices[4], glm::vec3(0, 0, 1));
  EXPECT_EQ(g.normals[0], glm::vec3(0, 0, 1));
  EXPECT_NEAR(g.normals[3].y, 1.0f, 1e-6f);
  EXPECT_TRUE(g.colors.empty());
}

// VTK, SolidWorks and others write "solid" into the binary header: the size decides.
TEST(StlReader, BinaryWhoseHeaderStartsWithSolidIsReadAsBinary) {
  std::vector<Facet> facets(3, Facet{{0, 0, 1}, {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}});
  const std::string bytes = binaryStl(facets, "solid ascii? no, binary");
  ASSERT_EQ(bytes.substr(0, 5), "solid");
  auto geometries = hes_test::collectGeometries(read(bytes));
  ASSERT_EQ(geometries.size(), 1u);
  EXPECT_EQ(geometries[0]->triangleCount(), 3u);
}

TEST(StlReader, BinaryWithTrailingBytesWarns) {
  std::vector<Facet> facets(2, Facet{{0, 0, 1}, {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}});
  const std::string bytes = binaryStl(facets) + "trailer";
  sg::NodeResult r = hes::stl::readStl(bytes, "trail.stl", {});
  ASSERT_TRUE(r.ok()) << r.message();
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].byteOffset, 84 + 2 * 50);
  EXPECT_NE(r.warnings[0].message.find("7 bytes"), std::string::npos) << r.warnings[0].format();
  EXPECT_EQ(hes_test::collectGeometries(r.object())[0]->triangleCount(), 2u);
}

TEST(StlReader, EmptyBinaryIsAnEmptyScene) {
  sg::NodeResult r = hes::stl::readStl(binaryStl({}), "empty.stl", {});
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_TRUE(stl_test::trianglesOf(r.object()).empty());
}

TEST(StlReader, WeldMakesAnIndexedMeshWithSharedCorners) {
  // A unit square of two triangles sharing the diagonal; -0 and +0 are the same position.
  const std::string text =
      "solid sq\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
      "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex -0 0 0\nvertex 1 1 0\n"
      "vertex 0 1 0\nendloop\nendfacet\nendsolid sq\n";
  sg::Options weld;
  weld.set("stl.weld", "true");
  auto geometries = hes_test::collectGeometries(read(text, weld));
  ASSERT_EQ(geometries.size(), 1u);
  const sg::Geometry& g = *geometries[0];
  EXPECT_EQ(g.vertices.size(), 4u);
  ASSERT_EQ(g.primitives.size(), 1u);
  EXPECT_TRUE(g.primitives[0].indexed());
  EXPECT_EQ(g.primitives[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  ASSERT_EQ(g.normals.size(), 4u);
  for (const auto& n : g.normals)
    EXPECT_NEAR(n.z, 1.0f, 1e-6f);
  EXPECT_TRUE(g.validate().empty()) << g.validate();
}

TEST(StlReader, LiverSurfaceHasItsFacetsAndSize) {
  const auto file = stl_test::liverStl();
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  auto bytes = sg::readFileBytes(file);
  ASSERT_TRUE(std::holds_alternative<std::string>(bytes));
  sg::NodeResult r = hes::stl::readStl(std::get<std::string>(bytes), file.string(), {});
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_TRUE(r.warnings.empty());
  auto geometries = hes_test::collectGeometries(r.object());
  ASSERT_EQ(geometries.size(), 1u);
  EXPECT_EQ(geometries[0]->triangleCount(), 49992u);
  EXPECT_EQ(geometries[0]->vertices.size(), 3u * 49992u);
  const sg::BoundingBox box = sg::computeBound(*r.object());
  EXPECT_NEAR(box.size().x, 208.05, 0.5);
  EXPECT_NEAR(box.size().y, 167.47, 0.5);
  EXPECT_NEAR(box.size().z, 189.71, 0.5);
}

// A closed genus-0 surface of F triangles has F/2 + 2 vertices (Euler): welding must find them.
TEST(StlReader, LiverSurfaceWeldsIntoAClosedMesh) {
  sg::Registry registry;
  sg::Options weld;
  weld.set("stl.weld", "1");
  sg::NodeResult r = registry.readNode(stl_test::liverStl(), weld);
  ASSERT_TRUE(r.ok()) << r.message();
  auto geometries = hes_test::collectGeometries(r.object());
  ASSERT_EQ(geometries.size(), 1u);
  EXPECT_EQ(geometries[0]->vertices.size(), 49992u / 2 + 2);
  EXPECT_EQ(geometries[0]->triangleCount(), 49992u);
  EXPECT_TRUE(geometries[0]->validate().empty());
}

TEST(StlReader, RegistryFindsThePlugin) {
  sg::Registry registry;
  ASSERT_NE(registry.findPlugin(HES_PLUGIN_READER_WRITER, "stl"), nullptr)
      << registry.describeSearch();
  hes_test::TempDir dir;
  hes_test::writeText(dir / "t.STL", kTwoFacets);
  sg::NodeResult r = registry.readNode(dir / "t.STL");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(stl_test::trianglesOf(r.object()).size(), 2u);
}
