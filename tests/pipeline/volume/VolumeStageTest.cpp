// The volume stage: a MetaImage file as the first stage of a chain, geometry kept, bad files
// refused by name, in the library and through hes-pipeline.
#include <gtest/gtest.h>

#include <cmath>

#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "pipeline/io/MetaImage.h"
#include "pipeline/stage/Runner.h"

namespace fs = std::filesystem;
namespace hp = hes::pipeline;

namespace {

class Quiet : public hp::RunObserver {
 public:
  void stageStarted(std::size_t, std::size_t, const std::string&) override {}
  void stageFinished(std::size_t, const std::string&, double, bool) override {}
};

// An oblique grid off origin, so that a reader dropping any part of the geometry is caught.
hp::VolumeGeometry obliqueGrid() {
  hp::VolumeGeometry g;
  g.dims = {12, 10, 7};
  g.spacing = {0.75, 0.8, 2.5};
  g.origin = {-101.5, 33.25, 7.0};
  const double c = std::cos(0.3), s = std::sin(0.3);
  g.direction = glm::dmat3(glm::dvec3(c, s, 0.0), glm::dvec3(-s, c, 0.0), glm::dvec3(0, 0, 1));
  return g;
}

hp::RunOutcome runVolumeStage(const std::string& file) {
  sg::Registry registry;
  auto stage = hp::loadStage(registry, "volume");
  EXPECT_TRUE(std::holds_alternative<sg::ref_ptr<hp::Stage>>(stage));
  if (!std::holds_alternative<sg::ref_ptr<hp::Stage>>(stage)) return {};
  Quiet quiet;
  return hp::runChain({std::get<sg::ref_ptr<hp::Stage>>(stage)}, {{{"file", file}}}, {}, quiet);
}

hes_test::CommandResult pipeline(const std::vector<std::string>& args) {
  return hes_test::run((hes_test::binDir() / "hes-pipeline").string(), args);
}

}  // namespace

TEST(VolumeStage, ReadsAMetaImageWithItsGeometry) {
  hes_test::TempDir dir;
  auto image = hp::ImageVolume::create(obliqueGrid(), 0.0f);
  for (std::size_t n = 0; n < image->voxels.size(); ++n)
    image->voxels[n] = float(n % 97) - 20.5f;
  for (const char* name : {"v.mha", "v.mhd"}) {
    ASSERT_FALSE(hp::writeMetaImage(*image, dir / name));
    auto outcome = runVolumeStage((dir / name).string());
    ASSERT_TRUE(outcome.ok()) << outcome.error->format();
    const auto* read = dynamic_cast<const hp::ImageVolume*>(outcome.outputs.at(0).get());
    ASSERT_NE(read, nullptr);
    EXPECT_TRUE(read->geometry.sameGrid(obliqueGrid(), 1e-6)) << name;
    EXPECT_EQ(read->voxels, image->voxels) << name;
    ASSERT_EQ(outcome.stages.size(), 1u);
    EXPECT_EQ(outcome.stages[0].name, "volume");
    EXPECT_EQ(outcome.stages[0].counts.back(), (std::pair<std::string, double>("voxels", 840)));
  }
}

TEST(VolumeStage, RefusesMissingAndBadFilesNamingThem) {
  hes_test::TempDir dir;
  const auto missing = (dir / "missing.mha").string();
  auto outcome = runVolumeStage(missing);
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.error->format().find("missing.mha"), std::string::npos)
      << outcome.error->format();

  hes_test::writeText(dir / "garbage.mha", "this is not a MetaImage\n\x01\x02");
  outcome = runVolumeStage((dir / "garbage.mha").string());
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.error->format().find("garbage.mha"), std::string::npos)
      << outcome.error->format();

  // A header promising more voxels than the file holds.
  hes_test::writeText(dir / "short.mha",
                      "ObjectType = Image\nNDims = 3\nDimSize = 100 100 100\n"
                      "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n1234");
  outcome = runVolumeStage((dir / "short.mha").string());
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.error->format().find("short.mha"), std::string::npos)
      << outcome.error->format();

  outcome = runVolumeStage("");
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.error->format().find("'file'"), std::string::npos) << outcome.error->format();
}

TEST(VolumeStage, BadFilesExitNonZeroThroughHesPipeline) {
  hes_test::TempDir dir;
  hes_test::writeText(dir / "garbage.mha", "garbage");
  const std::string preset = R"({"stages":[{"stage":"volume","parameters":{"file":")" +
                             (dir / "garbage.mha").string() +
                             R"("}},{"stage":"levelset","parameters":{"seeds":"1,1,1;2,2,2;3,3,3",)"
                             R"("lower":0,"upper":1},"save":")" +
                             (dir / "mask.mha").string() + "\"}]}";
  hes_test::writeText(dir / "p.json", preset);
  auto run = pipeline({"run", (dir / "p.json").string(), "--quiet"});
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.err.find("garbage.mha"), std::string::npos) << run.err;

  auto segment = pipeline({"segment", "--volume", (dir / "none.mha").string(), "--seed", "1,1,1",
                           "--seed", "2,2,2", "--seed", "3,3,3", "--lower", "0", "--upper", "1",
                           "--out", (dir / "mask.mha").string(), "--quiet"});
  EXPECT_NE(segment.exitCode, 0);
  EXPECT_NE(segment.err.find("none.mha"), std::string::npos) << segment.err;
  EXPECT_FALSE(fs::exists(dir / "mask.mha"));
}

TEST(VolumeStage, IsListedByHesPipelineStages) {
  auto result = pipeline({"stages"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("volume: reads a MetaImage"), std::string::npos) << result.out;
}
