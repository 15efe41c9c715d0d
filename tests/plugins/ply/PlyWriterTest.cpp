#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <string>

#include "PlyReader.h"
#include "PlyTestFile.h"
#include "PlyWriter.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"

namespace fs = std::filesystem;

namespace {

using ply_test::geometryOf;

// A mesh with every attribute, with values that a float file must keep bit for bit: random
// floats, and colours that are whole steps of 1/255 (the file stores bytes), computed as the
// reader computes them.
float channel(std::mt19937& random) {
  return float(double(random() % 256) / 255.0);
}

sg::ref_ptr<sg::Geometry> makeMesh(std::size_t vertices, bool withNormals = true) {
  std::mt19937 random(42);
  std::uniform_real_distribution<float> coordinate(-1000.0f, 1000.0f);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  auto g = sg::Geometry::create();
  g->name = "mesh";
  g->texCoords.resize(1);
  for (std::size_t i = 0; i < vertices; ++i) {
    g->vertices.emplace_back(coordinate(random), coordinate(random), coordinate(random));
    if (withNormals)
      g->normals.push_back(glm::normalize(glm::vec3(unit(random), unit(random), 1.0f)));
    g->colors.emplace_back(channel(random), channel(random), channel(random), channel(random));
    g->texCoords[0].emplace_back(unit(random), unit(random) * 3.0f);
  }
  std::vector<std::uint32_t> indices;
  for (std::size_t t = 0; t + 2 < vertices; ++t)
    indices.insert(indices.end(), {std::uint32_t(t), std::uint32_t(t + 1), std::uint32_t(t + 2)});
  g->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, indices));
  g->dirty();
  return g;
}

sg::ref_ptr<sg::Geometry> writeAndRead(const sg::Node& node, const sg::Options& options,
                                       std::string* bytes = nullptr) {
  hes_test::TempDir dir;
  const fs::path file = dir / "written.ply";
  const sg::WriteResult written = hes::ply::writePly(node, file, options);
  EXPECT_TRUE(written.ok()) << written.message();
  const std::string text = hes_test::readText(file);
  if (bytes) *bytes = text;
  sg::Options noSmooth;
  noSmooth.set("ply.noSmooth", "1");
  return geometryOf(hes::ply::readPly(text, file.string(), noSmooth));
}

void expectSameMesh(const sg::Geometry& a, const sg::Geometry& b) {
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.colors, b.colors);
  EXPECT_EQ(a.texCoords, b.texCoords);
  ASSERT_EQ(a.primitives.size(), b.primitives.size());
  for (std::size_t i = 0; i < a.primitives.size(); ++i) {
    EXPECT_EQ(a.primitives[i].mode, b.primitives[i].mode);
    EXPECT_EQ(a.primitives[i].indices, b.primitives[i].indices);
  }
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, ReadsBackExactly) {
  sg::Options options;
  if (GetParam() != "default") options.set(GetParam(), "true");
  const auto original = makeMesh(500);
  std::string bytes;
  auto back = writeAndRead(*original, options, &bytes);
  ASSERT_TRUE(back);
  expectSameMesh(*original, *back);
  const std::string format = GetParam() == "ply.ascii"       ? "ascii"
                             : GetParam() == "ply.bigEndian" ? "binary_big_endian"
                                                             : "binary_little_endian";
  EXPECT_EQ(bytes.rfind("ply\nformat " + format + " 1.0\n", 0), 0u) << bytes.substr(0, 40);
  for (const char* line :
       {"element vertex 500\n", "property float nx\n", "property uchar red\n",
        "property uchar alpha\n", "property float texture_u\n", "property float texture_v\n",
        "element face 498\n", "property list uchar int vertex_indices\n"})
    EXPECT_NE(bytes.find(line), std::string::npos) << line;
}

INSTANTIATE_TEST_SUITE_P(Encodings, RoundTrip,
                         ::testing::Values("default", "ply.ascii", "ply.bigEndian"),
                         [](const auto& p) {
                           return p.param == "default" ? std::string("binaryLittleEndian")
                                                       : p.param.substr(4);
                         });

TEST(PlyWriter, BinaryLittleEndianLayoutIsAsDeclared) {
  auto g = sg::Geometry::create();
  g->vertices = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  g->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {2, 0, 1}));
  hes_test::TempDir dir;
  ASSERT_TRUE(hes::ply::writePly(*g, dir / "t.ply", {}).ok());
  const std::string bytes = hes_test::readText(dir / "t.ply");
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment written by HES\nelement vertex 3\n"
      "property float x\nproperty float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  ASSERT_EQ(bytes.substr(0, header.size()), header);
  ASSERT_EQ(bytes.size(), header.size() + 3 * 12 + 1 + 3 * 4);
  float second = 0;
  std::memcpy(&second, bytes.data() + header.size() + 4, 4);
  EXPECT_EQ(second, 2.0f);
  EXPECT_EQ(bytes[header.size() + 36], 3);
  EXPECT_EQ(bytes[header.size() + 37], 2);
}

TEST(PlyWriter, AppliesTransformsAndMergesGeometries) {
  auto root = sg::Group::create();
  auto transform = sg::Transform::create();
  transform->matrix =
      glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(10, 0, 0)), glm::dvec3(2.0, 1.0, 1.0));
  auto a = sg::Geometry::create();
  a->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  a->normals = {glm::normalize(glm::vec3(1, 1, 0)), {0, 0, 1}, {0, 0, 1}};
  a->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {0, 1, 2}));
  auto b = sg::Geometry::create();
  b->vertices = {{0, 0, 5}, {1, 0, 5}, {1, 1, 5}, {0, 1, 5}};
  b->normals = {{0, 0, 1}};
  b->normalBinding = sg::Binding::Overall;
  b->primitives.push_back(sg::PrimitiveSet::arrays(sg::PrimitiveMode::Quads, 0, 4));
  transform->addChild(a);
  root->addChild(transform);
  root->addChild(b);

  auto back = writeAndRead(*root, {});
  ASSERT_TRUE(back);
  ASSERT_EQ(back->vertices.size(), 7u);
  EXPECT_EQ(back->vertices[1], glm::vec3(12, 0, 0));
  EXPECT_EQ(back->vertices[2], glm::vec3(10, 1, 0));
  EXPECT_EQ(back->vertices[6], glm::vec3(0, 1, 5));
  ASSERT_EQ(back->normals.size(), 7u);
  // The inverse transpose of scale(2,1,1) turns (1,1,0)/sqrt2 into (0.5,1,0), normalised.
  const glm::vec3 expected = glm::normalize(glm::vec3(0.5f, 1.0f, 0.0f));
  EXPECT_NEAR(glm::length(back->normals[0] - expected), 0.0f, 1e-6f);
  EXPECT_EQ(back->normals[5], glm::vec3(0, 0, 1));
  EXPECT_EQ(back->primitives.at(0).indices,
            (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 3, 5, 6}));
  EXPECT_TRUE(back->colors.empty());  // neither geometry has colours
}

TEST(PlyWriter, KeepsAnAttributeOnlyWhenEveryGeometryHasIt) {
  auto root = sg::Group::create();
  root->addChild(makeMesh(4));
  root->addChild(makeMesh(4, false));
  auto back = writeAndRead(*root, {});
  ASSERT_TRUE(back);
  EXPECT_EQ(back->vertices.size(), 8u);
  EXPECT_TRUE(back->normals.empty());
  EXPECT_EQ(back->colors.size(), 8u);
  EXPECT_EQ(back->texCoords.at(0).size(), 8u);
}

TEST(PlyWriter, WritesOnlyTheActiveChildrenOfASwitch) {
  auto sw = sg::Switch::create();
  sw->addChild(makeMesh(3), false);
  sw->addChild(makeMesh(5), true);
  auto back = writeAndRead(*sw, {});
  ASSERT_TRUE(back);
  EXPECT_EQ(back->vertices.size(), 5u);
}

TEST(PlyWriter, PointCloudsHaveNoFaceElement) {
  auto g = sg::Geometry::create();
  g->vertices = {{1, 2, 3}, {4, 5, 6}};
  g->primitives.push_back(sg::PrimitiveSet::arrays(sg::PrimitiveMode::Points, 0, 2));
  std::string bytes;
  auto back = writeAndRead(*g, {}, &bytes);
  ASSERT_TRUE(back);
  EXPECT_EQ(bytes.find("element face"), std::string::npos);
  EXPECT_EQ(back->primitives.at(0).mode, sg::PrimitiveMode::Points);
  EXPECT_EQ(back->vertices, g->vertices);
}

TEST(PlyWriter, RefusesWhatItCannotWrite) {
  hes_test::TempDir dir;
  const auto empty = hes::ply::writePly(*sg::Group::create(), dir / "e.ply", {});
  EXPECT_EQ(empty.status(), sg::WriteStatus::Error);
  EXPECT_NE(empty.message().find("no geometry"), std::string::npos) << empty.message();

  auto bad = sg::Geometry::create();
  bad->vertices = {{0, 0, 0}};
  bad->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {0, 0, 4}));
  const auto index = hes::ply::writePly(*bad, dir / "i.ply", {});
  EXPECT_EQ(index.status(), sg::WriteStatus::Error);
  EXPECT_NE(index.message().find("uses vertex 4"), std::string::npos) << index.message();

  bad->primitives.clear();
  bad->vertices[0].y = std::nanf("");
  const auto nan = hes::ply::writePly(*bad, dir / "n.ply", {});
  EXPECT_EQ(nan.status(), sg::WriteStatus::Error);
  EXPECT_NE(nan.message().find("not finite"), std::string::npos) << nan.message();

  const auto folder = hes::ply::writePly(*makeMesh(3), dir / "no" / "such" / "folder.ply", {});
  EXPECT_EQ(folder.status(), sg::WriteStatus::Error);
  EXPECT_NE(folder.message().find("folder.ply"), std::string::npos) << folder.message();
}

TEST(PlyWriter, RegistryWritesThroughThePlugin) {
  hes_test::TempDir dir;
  sg::Registry registry;
  const auto mesh = makeMesh(10);
  ASSERT_TRUE(registry.writeNode(*mesh, dir / "via-registry.ply").ok());
  auto back = geometryOf(registry.readNode(dir / "via-registry.ply"));
  ASSERT_TRUE(back);
  expectSameMesh(*mesh, *back);
  EXPECT_EQ(back->name, "via-registry");
}

TEST(PlyWriter, HesConvConvertsPlyToPly) {
  hes_test::TempDir dir;
  hes_test::writeText(dir / "cube.ply", ply_test::cube("ascii").bytes());
  const auto conv = (hes_test::binDir() / "hes-conv").string();
  const auto result = hes_test::run(
      conv, {(dir / "cube.ply").string(), (dir / "out.ply").string(), "-O", "ply.ascii"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::string text = hes_test::readText(dir / "out.ply");
  EXPECT_EQ(text.rfind("ply\nformat ascii 1.0\n", 0), 0u);
  // The reader smoothed the cube, so the output has normals.
  EXPECT_NE(text.find("property float nx"), std::string::npos);
  auto back = geometryOf(hes::ply::readPly(text, "out.ply", {}));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->triangleCount(), 12u);

  const auto plain = hes_test::run(
      conv, {(dir / "cube.ply").string(), (dir / "bin.ply").string(), "-O", "ply.noSmooth"});
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  const std::string binary = hes_test::readText(dir / "bin.ply");
  EXPECT_EQ(binary.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_EQ(binary.find("property float nx"), std::string::npos);
}

}  // namespace
