// hes-conv against osgconv, command line against command line: the same input converted by
// both with smoothing gives the same vertices and normals.

#include <gtest/gtest.h>

#include <string>

#include "hes_test/Command.h"
#include "hes_test/SceneCompare.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"

namespace fs = std::filesystem;

namespace {

struct Converted {
  sg::ref_ptr<sg::Geometry> geometry;
  std::size_t geometries = 0;
};

Converted readSingleGeometry(const fs::path& file) {
  const auto read = sg::Registry::instance().readNode(file);
  EXPECT_TRUE(read.ok()) << read.message();
  Converted c;
  if (!read.ok()) return c;
  const auto all = hes_test::collectGeometries(read.object());
  c.geometries = all.size();
  if (!all.empty()) c.geometry = all.front();
  return c;
}

void expectSameGeometry(const fs::path& ours, const fs::path& theirs) {
  const Converted a = readSingleGeometry(ours);
  const Converted b = readSingleGeometry(theirs);
  ASSERT_TRUE(a.geometry && b.geometry);
  ASSERT_EQ(a.geometries, 1u);
  ASSERT_EQ(b.geometries, 1u);
  ASSERT_EQ(a.geometry->vertices.size(), b.geometry->vertices.size());
  ASSERT_EQ(a.geometry->normals.size(), b.geometry->normals.size());
  ASSERT_EQ(a.geometry->triangleCount(), b.geometry->triangleCount());
  float worstPosition = 0.0f;
  float worstNormal = 0.0f;
  for (std::size_t i = 0; i < a.geometry->vertices.size(); ++i) {
    const glm::vec3 dp = a.geometry->vertices[i] - b.geometry->vertices[i];
    const glm::vec3 dn = a.geometry->normals[i] - b.geometry->normals[i];
    for (int k = 0; k < 3; ++k) {
      // osgconv writes six significant digits: compare positions relative to their size.
      worstPosition = std::max(
          worstPosition, std::abs(dp[k]) / std::max(1.0f, std::abs(b.geometry->vertices[i][k])));
      worstNormal = std::max(worstNormal, std::abs(dn[k]));
    }
  }
  EXPECT_LT(worstPosition, 1e-5f);
  EXPECT_LE(worstNormal, 1e-5f);
}

class HesConvVsOsgconv : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!hes_test::haveProgram("osgconv")) GTEST_SKIP() << "osgconv not installed";
  }
  hes_test::CommandResult hesConv(const std::vector<std::string>& args) {
    return hes_test::run((hes_test::binDir() / "hes-conv").string(), args);
  }
  hes_test::TempDir dir;
};

TEST_F(HesConvVsOsgconv, SmoothedLiverHasOsgconvsNormals) {
  const fs::path stl = hes_test::sharedData() / "liver-surface-msml" / "LiverSurface.stl";
  const auto ours = hesConv({stl.string(), (dir / "hes.osgt").string(), "--smooth"});
  ASSERT_EQ(ours.exitCode, 0) << ours.err;
  const auto theirs =
      hes_test::run("osgconv", {"--smooth", stl.string(), (dir / "osg.osgt").string()});
  ASSERT_EQ(theirs.exitCode, 0) << theirs.err;
  expectSameGeometry(dir / "hes.osgt", dir / "osg.osgt");
}

TEST_F(HesConvVsOsgconv, PlyCubeSplitsAtSharpEdgesLikeOsgconv) {
  // No normals in the file: both readers smooth at 90 degrees, so a cube's corners split.
  hes_test::writeText(dir / "cube.ply",
                      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\n"
                      "property float y\nproperty float z\nelement face 6\n"
                      "property list uchar int vertex_indices\nend_header\n"
                      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  const auto ours = hesConv({(dir / "cube.ply").string(), (dir / "hes.osgt").string()});
  ASSERT_EQ(ours.exitCode, 0) << ours.err;
  const auto theirs =
      hes_test::run("osgconv", {(dir / "cube.ply").string(), (dir / "osg.osgt").string()});
  ASSERT_EQ(theirs.exitCode, 0) << theirs.err;
  expectSameGeometry(dir / "hes.osgt", dir / "osg.osgt");
}

TEST_F(HesConvVsOsgconv, SampleOrganSmoothedLikeOsgconv) {
  const fs::path ply = hes_test::sourceDir() / "data" / "sample" / "organ.ply";
  const auto ours = hesConv({ply.string(), (dir / "hes.osgt").string(), "--smooth"});
  ASSERT_EQ(ours.exitCode, 0) << ours.err;
  const auto theirs =
      hes_test::run("osgconv", {"--smooth", ply.string(), (dir / "osg.osgt").string()});
  ASSERT_EQ(theirs.exitCode, 0) << theirs.err;
  expectSameGeometry(dir / "hes.osgt", dir / "osg.osgt");
}

}  // namespace
