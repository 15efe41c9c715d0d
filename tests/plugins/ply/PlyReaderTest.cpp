#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <tuple>

#include "PlyReader.h"
#include "PlyTestFile.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Geometry.h"

namespace {

using ply_test::cube;
using ply_test::geometryOf;
using ply_test::PlyTestFile;

const std::vector<std::string> kFormats = {"ascii", "binary_little_endian", "binary_big_endian"};

sg::Options noSmooth() {
  sg::Options options;
  options.set("ply.noSmooth", "true");
  return options;
}

sg::NodeResult read(const PlyTestFile& file, const sg::Options& options = noSmooth()) {
  return hes::ply::readPly(file.bytes(), "/some/folder/model.ply", options);
}

void expectCubeCorners(const sg::Geometry& g) {
  ASSERT_EQ(g.vertices.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i)
    EXPECT_EQ(g.vertices[i], glm::vec3(ply_test::kCubeCorners[i][0], ply_test::kCubeCorners[i][1],
                                       ply_test::kCubeCorners[i][2]))
        << "vertex " << i;
}

// The triangles of a fan over each cube quad, as the reader should emit them.
std::vector<std::uint32_t> cubeFanIndices() {
  std::vector<std::uint32_t> out;
  for (const auto& q : ply_test::kCubeQuads)
    for (int k : {0, 1, 2, 0, 2, 3})
      out.push_back(std::uint32_t(q[std::size_t(k)]));
  return out;
}

void expectCubeFaces(const sg::Geometry& g) {
  ASSERT_EQ(g.primitives.size(), 1u);
  EXPECT_EQ(g.primitives[0].mode, sg::PrimitiveMode::Triangles);
  EXPECT_EQ(g.primitives[0].indices, cubeFanIndices());
}

// --- every format with every scalar type for the coordinates --------------------------------

class CoordinateTypes : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(CoordinateTypes, ReadsTheCube) {
  const auto& [format, type] = GetParam();
  auto g = geometryOf(read(cube(format, type)));
  ASSERT_TRUE(g);
  expectCubeCorners(*g);
  expectCubeFaces(*g);
  EXPECT_TRUE(g->normals.empty());
  EXPECT_TRUE(g->colors.empty());
  EXPECT_TRUE(g->texCoords.empty());
  EXPECT_EQ(g->name, "model");
  EXPECT_EQ(g->validate(), "");
}

INSTANTIATE_TEST_SUITE_P(
    AllFormats, CoordinateTypes,
    ::testing::Combine(::testing::ValuesIn(kFormats),
                       ::testing::Values("char", "uchar", "short", "ushort", "int", "uint", "float",
                                         "double", "int8", "uint8", "int16", "uint16", "int32",
                                         "uint32", "float32", "float64")),
    [](const auto& p) { return std::get<0>(p.param) + "_" + std::get<1>(p.param); });

// --- every integer type for face list counts and indices ------------------------------------

class IndexTypes
    : public ::testing::TestWithParam<std::tuple<std::string, std::string, std::string>> {};

TEST_P(IndexTypes, ReadsTheFaces) {
  const auto& [format, countType, indexType] = GetParam();
  auto g = geometryOf(read(cube(format, "float", countType, indexType)));
  ASSERT_TRUE(g);
  expectCubeCorners(*g);
  expectCubeFaces(*g);
}

INSTANTIATE_TEST_SUITE_P(AllFormats, IndexTypes,
                         ::testing::Combine(::testing::ValuesIn(kFormats),
                                            ::testing::Values("uchar", "char", "ushort", "short",
                                                              "uint", "int"),
                                            ::testing::Values("char", "uchar", "short", "ushort",
                                                              "int", "uint", "int32", "uint32")),
                         [](const auto& p) {
                           return std::get<0>(p.param) + "_" + std::get<1>(p.param) + "_" +
                                  std::get<2>(p.param);
                         });

// A large index in a wide unsigned type must not be read as negative.
TEST(PlyReader, ReadsUnsignedIndicesAboveTheSignedRange) {
  for (const auto& format : kFormats) {
    PlyTestFile file(format);
    file.header("element vertex 40000")
        .header("property float x")
        .header("property float y")
        .header("property float z")
        .header("element face 1")
        .header("property list uchar ushort vertex_indices");
    for (int i = 0; i < 40000; ++i)
      file.values("float", {double(i), 0, double(i % 2)}).end();
    file.value("uchar", 3).values("ushort", {0, 39999, 32768}).end();
    auto g = geometryOf(read(file));
    ASSERT_TRUE(g) << format;
    EXPECT_EQ(g->primitives.at(0).indices, (std::vector<std::uint32_t>{0, 39999, 32768})) << format;
  }
}

// --- vertex attributes under their common names ---------------------------------------------

TEST(PlyReader, ReadsNormalsColoursAndTextureCoordinates) {
  for (const auto& format : kFormats) {
    PlyTestFile file(format);
    file.header("element vertex 3")
        .header("property float x")
        .header("property float y")
        .header("property float z")
        .header("property float nx")
        .header("property float ny")
        .header("property float nz")
        .header("property uchar red")
        .header("property uchar green")
        .header("property uchar blue")
        .header("property uchar alpha")
        .header("property float s")
        .header("property float t")
        .header("element face 1")
        .header("property list uchar int vertex_indices");
    file.values("float", {0, 0, 0, 0, 0, 1})
        .values("uchar", {255, 0, 51, 255})
        .values("float", {0.25, 0.5})
        .end();
    file.values("float", {1, 0, 0, 0, 0, 1})
        .values("uchar", {0, 255, 0, 0})
        .values("float", {1, 0})
        .end();
    file.values("float", {0, 1, 0, 0, 0, 1})
        .values("uchar", {0, 0, 255, 102})
        .values("float", {0, 1})
        .end();
    file.value("uchar", 3).values("int", {0, 1, 2}).end();
    auto g = geometryOf(read(file, {}));  // normals present: nothing to smooth
    ASSERT_TRUE(g) << format;
    ASSERT_EQ(g->normals.size(), 3u);
    EXPECT_EQ(g->normals[1], glm::vec3(0, 0, 1));
    ASSERT_EQ(g->colors.size(), 3u);
    EXPECT_EQ(g->colors[0], glm::vec4(1.0f, 0.0f, float(51.0 / 255.0), 1.0f));
    EXPECT_EQ(g->colors[2], glm::vec4(0.0f, 0.0f, 1.0f, float(102.0 / 255.0)));
    ASSERT_EQ(g->texCoords.size(), 1u);
    ASSERT_EQ(g->texCoords[0].size(), 3u);
    EXPECT_EQ(g->texCoords[0][0], glm::vec2(0.25f, 0.5f));
    EXPECT_EQ(g->texCoords[0][2], glm::vec2(0.0f, 1.0f));
    EXPECT_EQ(g->validate(), "");
  }
}

TEST(PlyReader, ReadsFloatAndDiffuseColoursAndOpaqueWithoutAlpha) {
  PlyTestFile floats("ascii");
  floats.header("element vertex 1")
      .header("property float x")
      .header("property float y")
      .header("property float z")
      .header("property float red")
      .header("property float green")
      .header("property float blue");
  floats.values("float", {0, 0, 0, 0.5, 0.25, 1}).end();
  auto g = geometryOf(read(floats));
  ASSERT_TRUE(g);
  ASSERT_EQ(g->colors.size(), 1u);
  EXPECT_EQ(g->colors[0], glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));

  PlyTestFile diffuse("binary_big_endian");
  diffuse.header("element vertex 1")
      .header("property double x")
      .header("property double y")
      .header("property double z")
      .header("property uchar diffuse_red")
      .header("property uchar diffuse_green")
      .header("property uchar diffuse_blue");
  diffuse.values("double", {1, 2, 3}).values("uchar", {0, 255, 0});
  g = geometryOf(read(diffuse));
  ASSERT_TRUE(g);
  EXPECT_EQ(g->vertices.at(0), glm::vec3(1, 2, 3));
  ASSERT_EQ(g->colors.size(), 1u);
  EXPECT_EQ(g->colors[0], glm::vec4(0, 1, 0, 1));
}

class TexCoordNames : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(TexCoordNames, AreRead) {
  const auto& [s, t] = GetParam();
  PlyTestFile file("binary_little_endian");
  file.header("element vertex 2")
      .header("property float x")
      .header("property float y")
      .header("property float z")
      .header("property float " + s)
      .header("property float " + t);
  file.values("float", {0, 0, 0, 0.125, 0.75}).values("float", {1, 1, 1, 1, 0});
  auto g = geometryOf(read(file));
  ASSERT_TRUE(g);
  ASSERT_EQ(g->texCoords.size(), 1u);
  EXPECT_EQ(g->texCoords[0], (std::vector<glm::vec2>{{0.125f, 0.75f}, {1.0f, 0.0f}}));
}

INSTANTIATE_TEST_SUITE_P(CommonNames, TexCoordNames,
                         ::testing::Values(std::make_tuple("s", "t"), std::make_tuple("u", "v"),
                                           std::make_tuple("texture_u", "texture_v"),
                                           std::make_tuple("texture_s", "texture_t")),
                         [](const auto& p) { return std::get<0>(p.param); });

// --- polygons, unknown data ------------------------------------------------------------------

TEST(PlyReader, TriangulatesPolygonsAsFansIntoOneTriangleSet) {
  PlyTestFile file("ascii");
  file.header("element vertex 6")
      .header("property float x")
      .header("property float y")
      .header("property float z")
      .header("element face 2")
      .header("property list uchar uint vertex_index");
  for (int i = 0; i < 6; ++i)
    file.values("float", {std::cos(i), std::sin(i), 0}).end();
  file.value("uchar", 5).values("uint", {0, 1, 2, 3, 4}).end();
  file.value("uchar", 3).values("uint", {0, 4, 5}).end();
  auto g = geometryOf(read(file));
  ASSERT_TRUE(g);
  ASSERT_EQ(g->primitives.size(), 1u);
  EXPECT_EQ(g->primitives[0].mode, sg::PrimitiveMode::Triangles);
  EXPECT_EQ(g->primitives[0].indices,
            (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5}));
}

TEST(PlyReader, SkipsUnknownPropertiesAndElementsInEveryFormat) {
  for (const auto& format : kFormats) {
    PlyTestFile file(format);
    file.header("obj_info made by hand")
        .header("element material 2")
        .header("property uchar ambient_red")
        .header("property list ushort double coefficients")
        .header("element vertex 3")
        .header("property double quality")
        .header("property float x")
        .header("property list uint short junk")
        .header("property float y")
        .header("property float z")
        .header("property int16 flags")
        .header("element face 1")
        .header("property uchar intensity")
        .header("property list uchar float texcoord")
        .header("property list int int32 vertex_indices")
        .header("property list uchar uchar more")
        .header("element edge 1")
        .header("property int vertex1")
        .header("property int vertex2")
        .header("property list uchar int extra");
    file.value("uchar", 9).value("ushort", 2).values("double", {1.5, -2.5}).end();
    file.value("uchar", 7).value("ushort", 0).end();
    file.value("double", 0.5).value("float", 1).value("uint", 2).values("short", {-1, 1});
    file.values("float", {2, 3}).value("int16", 7).end();
    file.value("double", 0.5).value("float", 4).value("uint", 0).values("float", {5, 6});
    file.value("int16", 7).end();
    file.value("double", 0.5).value("float", 7).value("uint", 1).value("short", 3);
    file.values("float", {8, 9}).value("int16", 7).end();
    file.value("uchar", 1).value("uchar", 6).values("float", {0, 0, 1, 0, 1, 1});
    file.value("int", 3).values("int32", {2, 1, 0}).value("uchar", 2).values("uchar", {4, 4}).end();
    file.values("int", {0, 1}).value("uchar", 1).value("int", 5).end();
    auto g = geometryOf(read(file));
    ASSERT_TRUE(g) << format;
    EXPECT_EQ(g->vertices, (std::vector<glm::vec3>{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}})) << format;
    EXPECT_EQ(g->primitives.at(0).indices, (std::vector<std::uint32_t>{2, 1, 0})) << format;
    EXPECT_TRUE(g->texCoords.empty());
  }
}

TEST(PlyReader, ToleratesCrLfHeadersCommentsAndBlankLines) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\ncomment made on Windows\r\n\r\nelement vertex 3\r\n"
      "property float x\r\nproperty float y\r\nproperty float z\r\nelement face 1\r\n"
      "property list uchar int vertex_indices\r\nend_header\r\n"
      "0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n";
  auto g = geometryOf(hes::ply::readPly(text, "crlf.ply", noSmooth()));
  ASSERT_TRUE(g);
  EXPECT_EQ(g->vertices.size(), 3u);
  EXPECT_EQ(g->triangleCount(), 1u);
}

TEST(PlyReader, AsciiRecordsMayWrapAcrossLines) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 1 0\n0 0 1 0\n3 0\n1\n2";  // no final line break either
  auto g = geometryOf(hes::ply::readPly(text, "wrapped.ply", noSmooth()));
  ASSERT_TRUE(g);
  EXPECT_EQ(g->vertices.at(2), glm::vec3(0, 1, 0));
  EXPECT_EQ(g->triangleCount(), 1u);
}

TEST(PlyReader, PointCloudGivesPointsAndNoNormals) {
  for (const auto& format : kFormats) {
    PlyTestFile file(format);
    file.header("element vertex 4")
        .header("property float x")
        .header("property float y")
        .header("property float z");
    for (int i = 0; i < 4; ++i)
      file.values("float", {double(i), 1, 2}).end();
    auto g = geometryOf(read(file, {}));  // smoothing allowed, but there is nothing to smooth
    ASSERT_TRUE(g) << format;
    ASSERT_EQ(g->primitives.size(), 1u);
    EXPECT_EQ(g->primitives[0].mode, sg::PrimitiveMode::Points);
    EXPECT_FALSE(g->primitives[0].indexed());
    EXPECT_EQ(g->primitives[0].first, 0u);
    EXPECT_EQ(g->primitives[0].count, 4u);
    EXPECT_TRUE(g->normals.empty());
  }
}

TEST(PlyReader, SkipsFacesWithFewerThanThreeVerticesWithAWarning) {
  PlyTestFile file("ascii");
  file.header("element vertex 3")
      .header("property float x")
      .header("property float y")
      .header("property float z")
      .header("element face 3")
      .header("property list uchar int vertex_indices");
  file.values("float", {0, 0, 0}).end().values("float", {1, 0, 0}).end();
  file.values("float", {0, 1, 0}).end();
  file.value("uchar", 2).values("int", {0, 1}).end();
  file.value("uchar", 3).values("int", {0, 1, 2}).end();
  file.value("uchar", 0).end();
  const auto result = read(file);
  auto g = geometryOf(result);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->primitives.at(0).indices, (std::vector<std::uint32_t>{0, 1, 2}));
  ASSERT_EQ(result.warnings.size(), 1u);
  const std::string w = result.warnings[0].format();
  EXPECT_NE(w.find("model.ply:13:"), std::string::npos) << w;
  EXPECT_NE(w.find("face 0"), std::string::npos) << w;
  EXPECT_NE(w.find("1 more"), std::string::npos) << w;
}

// --- normals when the file has none, as OpenSceneGraph's PLY reader ------------------------

// osgconv (OpenSceneGraph 3.6.5, OSG_OPTIMIZER=OFF) on this triangulated cube writes a
// geometry whose triangles use 24 vertices, each with its face's axis normal: the reader's
// SmoothingVisitor at pi/2 splits every cube edge.
TEST(PlyReader, ComputesNormalsWithCreaseAngleHalfPiWhenAbsent) {
  PlyTestFile file("ascii");
  file.header("element vertex 8")
      .header("property float x")
      .header("property float y")
      .header("property float z")
      .header("element face 12")
      .header("property list uchar int vertex_indices");
  for (const auto& corner : ply_test::kCubeCorners)
    file.values("float", corner).end();
  for (const auto& q : ply_test::kCubeQuads) {
    file.value("uchar", 3).values("int", {double(q[0]), double(q[1]), double(q[2])}).end();
    file.value("uchar", 3).values("int", {double(q[0]), double(q[2]), double(q[3])}).end();
  }
  auto g = geometryOf(read(file, {}));
  ASSERT_TRUE(g);
  ASSERT_EQ(g->normals.size(), g->vertices.size());
  EXPECT_EQ(g->validate(), "");
  std::set<std::uint32_t> used;
  std::size_t triangles = 0;
  for (const auto& set : g->primitives)
    sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      ++triangles;
      const glm::vec3 face = glm::normalize(
          glm::cross(g->vertices[b] - g->vertices[a], g->vertices[c] - g->vertices[a]));
      for (std::uint32_t i : {a, b, c}) {
        used.insert(i);
        EXPECT_NEAR(glm::length(g->normals[i] - face), 0.0f, 1e-5f)
            << "vertex " << i << " normal " << g->normals[i].x << " " << g->normals[i].y << " "
            << g->normals[i].z;
      }
    });
  EXPECT_EQ(triangles, 12u);
  EXPECT_EQ(used.size(), 24u);
}

TEST(PlyReader, NoSmoothOptionLeavesNormalsOut) {
  auto g = geometryOf(read(cube("ascii"), noSmooth()));
  ASSERT_TRUE(g);
  EXPECT_TRUE(g->normals.empty());
  g = geometryOf(read(cube("ascii"), {}));
  ASSERT_TRUE(g);
  EXPECT_EQ(g->normals.size(), g->vertices.size());
}

// --- through the plugin --------------------------------------------------------------------

TEST(PlyReader, RegistryFindsThePluginAndNamesTheGeometryAfterTheFile) {
  hes_test::TempDir dir;
  hes_test::writeText(dir / "Box.PLY", cube("binary_little_endian").bytes());
  sg::Registry registry;
  const auto* plugin = registry.findPlugin(HES_PLUGIN_READER_WRITER, "ply");
  ASSERT_NE(plugin, nullptr) << registry.describeSearch();
  EXPECT_EQ(plugin->name, "ply");
  auto g = geometryOf(registry.readNode(dir / "Box.PLY", noSmooth()));
  ASSERT_TRUE(g);
  EXPECT_EQ(g->name, "Box");
  expectCubeCorners(*g);
}

}  // namespace
