// hes-pipeline liver: the paper's whole pipeline on the bundled phantom, its outputs, its report
// recomputed from the files it wrote, and its refusals.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/HapticNode.h"

namespace fs = std::filesystem;

namespace {

hes_test::CommandResult pipeline(const std::vector<std::string>& args) {
  return hes_test::run((hes_test::binDir() / "hes-pipeline").string(), args);
}

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

const sg::Geometry* firstGeometry(const sg::Node* node) {
  if (const auto* g = dynamic_cast<const sg::Geometry*>(node)) return g;
  if (const auto* group = dynamic_cast<const sg::Group*>(node)) {
    for (const auto& child : group->children) {
      if (const auto* g = firstGeometry(child.get())) return g;
    }
  }
  return nullptr;
}

class LiverCommand : public ::testing::Test {
 protected:
  // One phantom and one full run for the whole suite: the run takes a few seconds.
  static void SetUpTestSuite() {
    dir_ = new hes_test::TempDir();
    const auto made = pipeline({"phantom", (*dir_ / "phantom").string()});
    ASSERT_EQ(made.exitCode, 0) << made.err;
    run_ = new hes_test::CommandResult(
        pipeline({"liver", "--case", (*dir_ / "phantom").string(), "--out",
                  (*dir_ / "out").string(), "--keep", "--quiet"}));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete dir_;
  }
  static hes_test::TempDir* dir_;
  static hes_test::CommandResult* run_;
};

hes_test::TempDir* LiverCommand::dir_ = nullptr;
hes_test::CommandResult* LiverCommand::run_ = nullptr;

}  // namespace

TEST_F(LiverCommand, WritesTheSceneThePlyTheTexturesAndTheReport) {
  ASSERT_EQ(run_->exitCode, 0) << run_->err;
  const fs::path out = *dir_ / "out";
  for (const char* name :
       {"liver.osgt", "liver.ply", "liver_texture.png", "liver_normal.png", "report.json",
        "steps/02-levelset.mha", "steps/05-decimate-hpm.ply", "steps/06-decimate-lpm.ply"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  }
  EXPECT_NE(run_->out.find("12000 triangles"), std::string::npos) << run_->out;
  EXPECT_NE(run_->out.find("Against"), std::string::npos) << run_->out;
}

TEST_F(LiverCommand, ReportNamesEveryStepAndItsFigures) {
  ASSERT_EQ(run_->exitCode, 0) << run_->err;
  const auto report = readJson(*dir_ / "out" / "report.json");
  std::vector<std::string> names;
  for (const auto& stage : report["stages"])
    names.push_back(stage["name"].get<std::string>() +
                    (stage.contains("role") ? ":" + stage["role"].get<std::string>() : ""));
  EXPECT_EQ(names,
            (std::vector<std::string>{"dicom", "levelset", "surface", "smooth", "decimate:hpm",
                                      "decimate:lpm", "uv", "texture", "scene"}));
  EXPECT_EQ(report["preset"], "paper");
  EXPECT_EQ(report["triangles"]["hpm"], 12000);
  EXPECT_EQ(report["triangles"]["lpm"], 750);
  EXPECT_EQ(report["texture"]["degenerate_uv_triangles"], 0);
  EXPECT_LT(report["texture"]["stretch_p95"].get<double>(), 4.0);
  EXPECT_GT(report["total_ms"].get<double>(), 0.0);
  // The phantom's truth: close, and of about its volume.
  EXPECT_LT(report["truth"]["mean_distance_mm"].get<double>(), 3.0);
  EXPECT_LT(std::abs(report["truth"]["volume_change_percent"].get<double>()), 10.0);
  // Table 1 reached the stages.
  const auto& smooth = report["stages"][3];
  EXPECT_EQ(smooth["parameters"]["rounds"], "25");
  const auto& scene = report["stages"][8];
  EXPECT_EQ(scene["parameters"]["fresnel"], "0.09");
}

// The figures again, from the files alone.
TEST_F(LiverCommand, ReportAgreesWithTheFilesItWrote) {
  ASSERT_EQ(run_->exitCode, 0) << run_->err;
  const auto report = readJson(*dir_ / "out" / "report.json");
  sg::Registry registry;
  const auto ply = registry.readNode(*dir_ / "out" / "liver.ply");
  ASSERT_TRUE(ply.ok()) << ply.message();
  const auto* mesh = firstGeometry(ply.object().get());
  ASSERT_TRUE(mesh);
  EXPECT_EQ(mesh->triangleCount(), 12000u);
  ASSERT_EQ(mesh->texCoords.size(), 1u) << "texture coordinates in the PLY";
  double volume = 0.0;
  for (const auto& set : mesh->primitives) {
    sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      const glm::dvec3 p(mesh->vertices[a]), q(mesh->vertices[b]), r(mesh->vertices[c]);
      volume += glm::dot(p, glm::cross(q, r)) / 6.0;
    });
  }
  EXPECT_NEAR(volume / 1000.0, report["volume_ml"].get<double>(),
              1e-3 * report["volume_ml"].get<double>());

  const auto scene = registry.readNode(*dir_ / "out" / "liver.osgt");
  ASSERT_TRUE(scene.ok()) << scene.message();
  const auto* root = dynamic_cast<const sg::Group*>(scene.object().get());
  ASSERT_TRUE(root && !root->children.empty());
  const auto* haptic = dynamic_cast<const sg::HapticNode*>(root->children[0].get());
  ASSERT_TRUE(haptic) << "Group > HapticNode";
  EXPECT_DOUBLE_EQ(haptic->material.youngsModulusKPa, 5.0);
  const auto* geometry = firstGeometry(haptic);
  ASSERT_TRUE(geometry && geometry->stateSet);
  EXPECT_EQ(geometry->tangents.size(), geometry->vertices.size());
  EXPECT_EQ(geometry->stateSet->textures.size(), 2u);
  EXPECT_EQ(geometry->stateSet->textures.at(0).image->fileName, "liver_texture.png");
}

TEST_F(LiverCommand, OpenSceneGraphReadsTheScene) {
  ASSERT_EQ(run_->exitCode, 0) << run_->err;
  if (!hes_test::haveProgram("osgconv")) GTEST_SKIP() << "osgconv not installed";
  const fs::path copy = *dir_ / "from-osg.osgt";
  const auto converted =
      hes_test::run("osgconv", {(*dir_ / "out" / "liver.osgt").string(), copy.string()});
  EXPECT_EQ(converted.exitCode, 0) << converted.err;
  EXPECT_TRUE(fs::is_regular_file(copy));
  EXPECT_EQ(converted.err.find("Warning: Could not find"), std::string::npos) << converted.err;
}

TEST(LiverCommandRefusals, NamesWhatIsWrongAndWritesNothing) {
  hes_test::TempDir dir;
  const fs::path out = dir / "out";
  // No seeds and no window.
  auto result = pipeline({"liver", "--volume", (dir / "none.mha").string(), "--out", out.string()});
  EXPECT_NE(result.exitCode, 0);
  EXPECT_NE(result.err.find("--lower and --upper"), std::string::npos) << result.err;
  // An unknown preset.
  result = pipeline({"liver", "--volume", (dir / "none.mha").string(), "--seed", "1,1,1", "--seed",
                     "1,1,2", "--seed", "1,1,3", "--lower", "1", "--upper", "2", "--preset",
                     "no-such-preset", "--out", out.string()});
  EXPECT_NE(result.exitCode, 0);
  EXPECT_NE(result.err.find("no-such-preset"), std::string::npos) << result.err;
  // A preset with a step the pipeline has not, and one with a bad value.
  const fs::path badStep = dir / "bad-step.json", badValue = dir / "bad-value.json";
  std::ofstream(badStep) << R"({"smoothing": {"rounds": 3}})";
  std::ofstream(badValue) << R"({"decimate_hpm": {"triangles": 12001}})";
  result = pipeline({"liver", "--volume", (dir / "none.mha").string(), "--seed", "1,1,1", "--seed",
                     "1,1,2", "--seed", "1,1,3", "--lower", "1", "--upper", "2", "--preset",
                     badStep.string(), "--out", out.string()});
  EXPECT_NE(result.exitCode, 0);
  EXPECT_NE(result.err.find("unknown step 'smoothing'"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out / "liver.osgt"));
  EXPECT_FALSE(fs::exists(out / "report.json"));
}
