// The reader against OpenSceneGraph 3.6.5's PLY plugin: osgconv converts the same file to .osgt,
// and the geometry it writes (vertex count, and the position and normal at every triangle
// corner) must be what readPly gives, normals within 1e-5.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "PlyReader.h"
#include "PlyTestFile.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"

namespace {

struct Corner {
  glm::vec3 position;
  glm::vec3 normal;
};

struct OsgtGeometry {
  std::size_t vertexCount = 0;
  std::vector<Corner> corners;
};

// Just enough of osgt to read one geometry as osgconv writes it: the first "vector N {" after a
// keyword, and the triangle indices of every DrawElements set.
class OsgtTokens {
 public:
  explicit OsgtTokens(const std::string& text) {
    std::istringstream in(text);
    for (std::string t; in >> t;)
      tokens_.push_back(t);
  }
  std::vector<double> vectorAfter(const std::string& keyword, std::size_t components,
                                  std::size_t from = 0) const {
    std::vector<double> out;
    std::size_t i = find(keyword, from);
    i = find("vector", i);
    if (i + 2 >= tokens_.size()) return out;
    const std::size_t n = std::stoul(tokens_[i + 1]) * components;
    for (std::size_t k = 0; k < n && i + 3 + k < tokens_.size(); ++k)
      out.push_back(std::stod(tokens_[i + 3 + k]));
    return out;
  }
  std::vector<std::uint32_t> triangleIndices() const {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i + 1 < tokens_.size(); ++i)
      if (tokens_[i] == "Mode" && tokens_[i + 1] == "TRIANGLES")
        for (double v : vectorAfter("Mode", 1, i))
          out.push_back(std::uint32_t(v));
    return out;
  }

 private:
  std::size_t find(const std::string& token, std::size_t from) const {
    for (std::size_t i = from; i < tokens_.size(); ++i)
      if (tokens_[i] == token) return i;
    return tokens_.size();
  }
  std::vector<std::string> tokens_;
};

OsgtGeometry parseOsgconvOutput(const std::string& text) {
  OsgtTokens tokens(text);
  const auto vertices = tokens.vectorAfter("VertexArray", 3);
  const auto normals = tokens.vectorAfter("NormalArray", 3);
  OsgtGeometry g;
  g.vertexCount = vertices.size() / 3;
  if (normals.size() != vertices.size()) return g;
  for (std::uint32_t i : tokens.triangleIndices()) {
    if (i >= g.vertexCount) return {};
    g.corners.push_back({{vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]},
                         {normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]}});
  }
  return g;
}

void expectSameAsOsgconv(const ply_test::PlyTestFile& file, const std::string& name) {
  if (!hes_test::haveProgram("osgconv")) GTEST_SKIP() << "osgconv (openscenegraph) not installed";
  hes_test::TempDir dir;
  const auto input = dir / (name + ".ply");
  const auto output = dir / (name + ".osgt");
  hes_test::writeText(input, file.bytes());
  const auto conv =
      hes_test::run("osgconv", {input.string(), output.string()}, {"OSG_OPTIMIZER=OFF"});
  ASSERT_EQ(conv.exitCode, 0) << conv.err;
  const OsgtGeometry osg = parseOsgconvOutput(hes_test::readText(output));
  ASSERT_FALSE(osg.corners.empty()) << hes_test::readText(output);

  auto g = ply_test::geometryOf(hes::ply::readPly(file.bytes(), input.string(), {}));
  ASSERT_TRUE(g);
  EXPECT_EQ(g->vertices.size(), osg.vertexCount);
  std::vector<Corner> ours;
  for (const auto& set : g->primitives)
    sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      for (std::uint32_t i : {a, b, c})
        ours.push_back({g->vertices[i], g->normals.at(i)});
    });
  ASSERT_EQ(ours.size(), osg.corners.size());
  // The same corners, in any order: the two may number split vertices differently.
  std::vector<bool> used(osg.corners.size(), false);
  for (const Corner& c : ours) {
    bool found = false;
    for (std::size_t k = 0; k < osg.corners.size() && !found; ++k) {
      if (used[k]) continue;
      if (glm::length(c.position - osg.corners[k].position) < 1e-5f &&
          glm::length(c.normal - osg.corners[k].normal) < 1e-5f)
        used[k] = found = true;
    }
    EXPECT_TRUE(found) << "no osgconv corner at (" << c.position.x << " " << c.position.y << " "
                       << c.position.z << ") with normal (" << c.normal.x << " " << c.normal.y
                       << " " << c.normal.z << ")";
  }
}

TEST(PlyOsgconv, QuadCubeMatches) {
  expectSameAsOsgconv(ply_test::cube("ascii"), "cube");
}

// A cone: its sides meet at 60 degrees (smoothed together), its base at more than 90 (split).
TEST(PlyOsgconv, ConeMatches) {
  ply_test::PlyTestFile file("binary_little_endian");
  const int sides = 6;
  file.header("element vertex " + std::to_string(sides + 2))
      .header("property float x")
      .header("property float y")
      .header("property float z")
      .header("element face " + std::to_string(2 * sides))
      .header("property list uchar int vertex_indices");
  file.values("float", {0, 0, 1}).values("float", {0, 0, 0});
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * std::numbers::pi * i / sides;
    file.values("float", {std::cos(a), std::sin(a), 0});
  }
  for (int i = 0; i < sides; ++i) {
    const double next = 2 + (i + 1) % sides;
    file.value("uchar", 3).values("int", {0, 2.0 + i, next});
    file.value("uchar", 3).values("int", {1, next, 2.0 + i});
  }
  expectSameAsOsgconv(file, "cone");
}

}  // namespace
