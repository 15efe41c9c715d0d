// The .osgt files HES writes against OpenSceneGraph 3.6's own reader (osgconv), and the .osgt
// files osgconv writes from PLY, STL and OBJ against HES's reader.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "OsgtReader.h"
#include "OsgtTestScene.h"
#include "OsgtWriter.h"
#include "hes_test/Command.h"
#include "hes_test/SceneCompare.h"
#include "hes_test/TestEnvironment.h"
#include "sg/core/ConstVisitor.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/HapticNode.h"
#include "sg/state/StateSet.h"
#include "sg/visitors/StatisticsVisitor.h"

namespace fs = std::filesystem;

namespace {

using Triangle = std::array<glm::vec3, 3>;

#define SKIP_WITHOUT_OSGCONV()                       \
  if (!hes_test::haveProgram("osgconv"))             \
  GTEST_SKIP() << "osgconv (OpenSceneGraph) is not " \
                  "installed"

// osgconv with its optimiser off (so it writes what it read) and warnings shown.
hes_test::CommandResult osgconv(const std::vector<std::string>& args) {
  return hes_test::run("osgconv", args, {"OSG_OPTIMIZER=OFF", "OSG_NOTIFY_LEVEL=NOTICE"});
}

sg::ref_ptr<sg::Node> readWithHes(const fs::path& file) {
  sg::Options options;
  options.set("osgt.loadImages", "false");
  const std::string text = hes_test::readText(file);
  sg::NodeResult result = hes::osgt::readOsgt(text, file.string(), options);
  EXPECT_TRUE(result.ok()) << result.message();
  for (const auto& w : result.warnings)
    ADD_FAILURE() << "unexpected warning: " << w.format();
  return result.object();
}

// Every triangle of a scene as its three corner positions, in traversal order.
std::vector<Triangle> trianglesOf(const sg::ref_ptr<sg::Node>& scene) {
  std::vector<Triangle> triangles;
  for (const auto& g : hes_test::collectGeometries(scene))
    for (const auto& set : g->primitives)
      sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        triangles.push_back({g->vertices.at(a), g->vertices.at(b), g->vertices.at(c)});
      });
  return triangles;
}

// osgconv writes six significant digits.
void expectSameTriangles(const std::vector<Triangle>& expected,
                         const std::vector<Triangle>& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (std::size_t t = 0; t < expected.size(); ++t)
    for (int corner = 0; corner < 3; ++corner)
      for (int k = 0; k < 3; ++k) {
        const float e = expected[t][corner][k];
        ASSERT_NEAR(e, actual[t][corner][k], 1e-5f * std::max(1.0f, std::abs(e)))
            << "triangle " << t << " corner " << corner;
      }
}

const sg::HapticNode* findHapticNode(const sg::ref_ptr<sg::Node>& scene) {
  struct Finder : sg::ConstVisitor {
    Finder() : sg::ConstVisitor(sg::TraversalMode::AllChildren) {}
    using sg::ConstVisitor::apply;
    void apply(const sg::Group& group) override { traverse(group); }
    void apply(const sg::HapticNode& node) override { found = &node; }
    const sg::HapticNode* found = nullptr;
  } finder;
  scene->accept(finder);
  return finder.found;
}

// The facets of a binary STL file, read here so the test knows the geometry independently.
std::vector<Triangle> readBinaryStl(const fs::path& file) {
  const std::string bytes = hes_test::readText(file);
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  EXPECT_EQ(bytes.size(), 84 + std::size_t(count) * 50);
  std::vector<Triangle> triangles(count);
  for (std::uint32_t i = 0; i < count; ++i)
    std::memcpy(triangles[i].data(), bytes.data() + 84 + std::size_t(i) * 50 + 12, 36);
  return triangles;
}

fs::path liverStl() {
  return hes_test::sharedData() / "liver-surface-msml" / "LiverSurface.stl";
}

// A 2x2 RGB image in the plain PPM format OpenSceneGraph's pnm plugin reads, so a texture the
// scene references exists and osgconv has nothing to warn about.
void writePpm(const fs::path& file) {
  hes_test::writeText(file, "P3\n2 2\n255\n255 0 0  0 255 0\n0 0 255  255 255 255\n");
}

// (a) What HES writes, osgconv reads without a word and writes back with the same geometry.
// The face culling of every state set that has one, in traversal order (all children, switched
// off too). osgconv may add state sets of its own, without culling.
struct CullingCollector : sg::ConstVisitor {
  CullingCollector() : sg::ConstVisitor(sg::TraversalMode::AllChildren) {}
  void apply(const sg::Node& node) override {
    if (node.stateSet && node.stateSet->faceCulling) found.push_back(*node.stateSet->faceCulling);
  }
  void apply(const sg::Group& group) override {
    apply(static_cast<const sg::Node&>(group));
    traverse(group);
  }
  std::vector<sg::FaceCulling> found;
};

TEST(OsgtInterop, OsgconvReadsTheSceneHesWrites) {
  SKIP_WITHOUT_OSGCONV();
  hes_test::TempDir dir;
  auto scene = hes_test::makeOsgtTestScene();
  ASSERT_TRUE(hes::osgt::writeOsgt(*scene, dir / "scene.osgt", {}).ok());
  writePpm(dir / "liver texture.ppm");

  hes_test::CommandResult r =
      osgconv({(dir / "scene.osgt").string(), (dir / "back.osgt").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "") << "osgconv warned";

  sg::ref_ptr<sg::Node> back = readWithHes(dir / "back.osgt");
  ASSERT_TRUE(back);
  const sg::SceneStatistics before = sg::collectStatistics(*scene);
  const sg::SceneStatistics after = sg::collectStatistics(*back);
  EXPECT_EQ(before.vertices, after.vertices);
  EXPECT_EQ(before.triangles, after.triangles);
  EXPECT_EQ(before.geometries, after.geometries);
  EXPECT_EQ(before.transforms, after.transforms);
  EXPECT_EQ(before.switches, after.switches);

  // State that OpenSceneGraph carries through unchanged.
  ASSERT_TRUE(back->stateSet);
  const sg::StateSet& state = *back->stateSet;
  ASSERT_EQ(state.program.shaders.size(), scene->stateSet->program.shaders.size());
  for (std::size_t i = 0; i < state.program.shaders.size(); ++i) {
    EXPECT_EQ(state.program.shaders[i].stage, scene->stateSet->program.shaders[i].stage);
    EXPECT_EQ(state.program.shaders[i].source, scene->stateSet->program.shaders[i].source);
  }
  ASSERT_EQ(state.textures.size(), 2u);
  EXPECT_EQ(state.textures.at(0).wrapT, sg::Wrap::MirroredRepeat);
  ASSERT_TRUE(state.textures.at(2).image);
  EXPECT_EQ(state.textures.at(2).image->fileName, "liver texture.ppm");
  EXPECT_EQ(state.uniforms.size(), scene->stateSet->uniforms.size());
  EXPECT_EQ(state.faceCulling, sg::FaceCulling::Front);
  // Every culling setting of the scene comes back, BACK too (which OSG does not write).
  CullingCollector wrote, read;
  scene->accept(wrote);
  back->accept(read);
  EXPECT_EQ(wrote.found, read.found);

  // Tangents ride in a vertex attribute array that HES's user data names.
  std::size_t withTangents = 0;
  for (const auto& g : hes_test::collectGeometries(back))
    if (g->name == "mesh") {
      ++withTangents;
      ASSERT_EQ(g->tangents.size(), g->vertices.size());
      EXPECT_EQ(g->tangents[1], glm::vec4(1, 0, 0, -1));
    }
  EXPECT_GT(withTangents, 0u);
}

// sg::HapticNode survives OpenSceneGraph as a group with user data, children and all.
TEST(OsgtInterop, HapticNodeSurvivesOsgconv) {
  SKIP_WITHOUT_OSGCONV();
  hes_test::TempDir dir;
  auto root = sg::Group::create();
  auto haptic = sg::HapticNode::create();
  haptic->name = "liver";
  haptic->material.youngsModulusKPa = 13.0;  // F4
  haptic->material.poissonRatio = 0.45;
  haptic->material.damping = 0.25;
  auto mesh = sg::Geometry::create();
  mesh->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {0, 1, 2}));
  haptic->addChild(mesh);
  root->addChild(haptic);
  ASSERT_TRUE(hes::osgt::writeOsgt(*root, dir / "h.osgt", {}).ok());

  hes_test::CommandResult r = osgconv({(dir / "h.osgt").string(), (dir / "h2.osgt").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  sg::ref_ptr<sg::Node> back = readWithHes(dir / "h2.osgt");
  ASSERT_TRUE(back);
  const sg::HapticNode* found = findHapticNode(back);
  ASSERT_NE(found, nullptr) << hes_test::readText(dir / "h2.osgt");
  EXPECT_EQ(found->name, "liver");
  EXPECT_EQ(found->material.youngsModulusKPa, 13.0);
  EXPECT_EQ(found->material.poissonRatio, 0.45);
  EXPECT_EQ(found->material.damping, 0.25);
  ASSERT_EQ(found->children.size(), 1u);
  EXPECT_EQ(sg::collectStatistics(*found).triangles, 1u);
}

// (a) The real liver mesh, converted by hes-conv, through osgconv and back.
TEST(OsgtInterop, LiverConvertedByHesConvSurvivesOsgconv) {
  SKIP_WITHOUT_OSGCONV();
  ASSERT_TRUE(fs::exists(liverStl())) << liverStl();
  hes_test::TempDir dir;
  hes_test::CommandResult conv =
      hes_test::run((hes_test::binDir() / "hes-conv").string(),
                    {liverStl().string(), (dir / "liver.osgt").string()});
  ASSERT_EQ(conv.exitCode, 0) << conv.err;

  hes_test::CommandResult r =
      osgconv({(dir / "liver.osgt").string(), (dir / "liver2.osgt").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");

  sg::ref_ptr<sg::Node> ours = readWithHes(dir / "liver.osgt");
  sg::ref_ptr<sg::Node> theirs = readWithHes(dir / "liver2.osgt");
  ASSERT_TRUE(ours && theirs);
  const sg::SceneStatistics a = sg::collectStatistics(*ours);
  const sg::SceneStatistics b = sg::collectStatistics(*theirs);
  EXPECT_EQ(a.triangles, 49992u);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.vertices, b.vertices);
  expectSameTriangles(trianglesOf(ours), trianglesOf(theirs));
}

// (b) osgconv's .osgt of a PLY grid: same vertices, in order, and the same faces.
TEST(OsgtInterop, HesReadsWhatOsgconvWritesFromPly) {
  SKIP_WITHOUT_OSGCONV();
  hes_test::TempDir dir;
  std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 9\nproperty float x\nproperty float y\n"
      "property float z\nelement face 8\nproperty list uchar int vertex_indices\nend_header\n";
  std::vector<glm::vec3> vertices;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) {
      vertices.push_back({0.5f * x, 0.25f * y, 0.0f});
      ply += std::to_string(0.5 * x) + " " + std::to_string(0.25 * y) + " 0\n";
    }
  std::vector<std::uint32_t> indices;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      const std::uint32_t a = y * 3 + x, b = a + 1, c = a + 4, d = a + 3;
      for (std::uint32_t i : {a, b, c, a, c, d})
        indices.push_back(i);
      ply += "3 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\n";
      ply += "3 " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
    }
  hes_test::writeText(dir / "grid.ply", ply);
  hes_test::CommandResult r = osgconv({(dir / "grid.ply").string(), (dir / "grid.osgt").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;

  sg::ref_ptr<sg::Node> scene = readWithHes(dir / "grid.osgt");
  ASSERT_TRUE(scene);
  auto geometries = hes_test::collectGeometries(scene);
  ASSERT_EQ(geometries.size(), 1u);
  const sg::Geometry& g = *geometries[0];
  EXPECT_EQ(g.vertices, vertices);
  ASSERT_EQ(g.primitives.size(), 1u);
  EXPECT_EQ(g.primitives[0].mode, sg::PrimitiveMode::Triangles);
  EXPECT_EQ(g.primitives[0].indices, indices);
  // OpenSceneGraph's PLY reader adds smoothed normals; a flat grid faces +z everywhere.
  ASSERT_EQ(g.normals.size(), vertices.size());
  for (const auto& n : g.normals)
    EXPECT_NEAR(n.z, 1.0f, 1e-6f);
  EXPECT_EQ(g.validate(), "");
}

// (b) osgconv's .osgt of an ASCII STL: the same facets, corner for corner.
TEST(OsgtInterop, HesReadsWhatOsgconvWritesFromStl) {
  SKIP_WITHOUT_OSGCONV();
  hes_test::TempDir dir;
  const std::vector<Triangle> facets = {
      Triangle{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)},
      Triangle{glm::vec3(1, 0, 0), glm::vec3(1, 1, 0), glm::vec3(0, 1, 0)},
      Triangle{glm::vec3(0, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 2.5f)}};
  std::string stl = "solid t\n";
  for (const auto& f : facets) {
    stl += "facet normal 0 0 1\nouter loop\n";
    for (const auto& v : f)
      stl += "vertex " + std::to_string(v.x) + " " + std::to_string(v.y) + " " +
             std::to_string(v.z) + "\n";
    stl += "endloop\nendfacet\n";
  }
  stl += "endsolid t\n";
  hes_test::writeText(dir / "t.stl", stl);
  hes_test::CommandResult r = osgconv({(dir / "t.stl").string(), (dir / "t.osgt").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;

  sg::ref_ptr<sg::Node> scene = readWithHes(dir / "t.osgt");
  ASSERT_TRUE(scene);
  expectSameTriangles(facets, trianglesOf(scene));
  const sg::SceneStatistics stats = sg::collectStatistics(*scene);
  // osgconv shares corners between facets; at most three a facet, at least every distinct one.
  EXPECT_GE(stats.vertices, 5u);
  EXPECT_LE(stats.vertices, 9u);
}

// (b) osgconv's .osgt of an OBJ with texture coordinates (its Y-up rotation turned off).
TEST(OsgtInterop, HesReadsWhatOsgconvWritesFromObj) {
  SKIP_WITHOUT_OSGCONV();
  hes_test::TempDir dir;
  hes_test::writeText(dir / "q.obj",
                      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
                      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                      "f 1/1/1 2/2/1 3/3/1 4/4/1\nf 1/1/1 2/2/1 5/3/1\n");
  hes_test::CommandResult r =
      osgconv({"-O", "noRotation", (dir / "q.obj").string(), (dir / "q.osgt").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;

  sg::ref_ptr<sg::Node> scene = readWithHes(dir / "q.osgt");
  ASSERT_TRUE(scene);
  const glm::vec3 v1(0, 0, 0), v2(1, 0, 0), v3(1, 1, 0), v4(0, 1, 0), v5(0.5f, 0.5f, 1);
  // The quad is split as a fan from its first corner.
  expectSameTriangles({{v1, v2, v3}, {v1, v3, v4}, {v1, v2, v5}}, trianglesOf(scene));
  auto geometries = hes_test::collectGeometries(scene);
  ASSERT_EQ(geometries.size(), 1u);
  const sg::Geometry& g = *geometries[0];
  ASSERT_EQ(g.texCoords.size(), 1u);
  ASSERT_EQ(g.texCoords[0].size(), g.vertices.size());
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    // Each corner keeps the texture coordinate the OBJ gave it (v5 took vt 3).
    const glm::vec3& v = g.vertices[i];
    const glm::vec2 expected = v == v5 ? glm::vec2(1, 1) : glm::vec2(v.x, v.y);
    EXPECT_EQ(g.texCoords[0][i], expected) << "vertex " << i;
  }
  ASSERT_EQ(g.normals.size(), g.vertices.size());
  EXPECT_EQ(g.normals[0], glm::vec3(0, 0, 1));
}

// (b) osgconv's .osgt of the real 50k-triangle liver: HES finds every facet of the STL.
TEST(OsgtInterop, HesReadsWhatOsgconvWritesFromTheLiverStl) {
  SKIP_WITHOUT_OSGCONV();
  ASSERT_TRUE(fs::exists(liverStl())) << liverStl();
  hes_test::TempDir dir;
  hes_test::CommandResult r = osgconv({liverStl().string(), (dir / "liver.osgt").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  sg::ref_ptr<sg::Node> scene = readWithHes(dir / "liver.osgt");
  ASSERT_TRUE(scene);
  const std::vector<Triangle> facets = readBinaryStl(liverStl());
  EXPECT_EQ(facets.size(), 49992u);
  expectSameTriangles(facets, trianglesOf(scene));
}

}  // namespace
