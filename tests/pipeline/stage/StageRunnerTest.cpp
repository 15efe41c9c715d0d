// The stage interface and the runner, through the plugins built in this tree.
#include <gtest/gtest.h>

#include <map>

#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/Runner.h"
#include "pipeline/volume/Volume.h"

namespace hp = hes::pipeline;

namespace {

struct SilentObserver : hp::RunObserver {
  std::vector<std::string> started;
  void stageStarted(std::size_t, std::size_t, const std::string& name) override {
    started.push_back(name);
  }
  void stageFinished(std::size_t, const std::string&, double, bool) override {}
};

sg::ref_ptr<hp::Stage> stage(sg::Registry& registry, const std::string& name) {
  auto loaded = hp::loadStage(registry, name);
  if (auto* error = std::get_if<sg::Diagnostic>(&loaded)) ADD_FAILURE() << error->format();
  auto* found = std::get_if<sg::ref_ptr<hp::Stage>>(&loaded);
  return found ? *found : sg::ref_ptr<hp::Stage>();
}

}  // namespace

TEST(StageRegistry, ListsTheBuiltStagesWithTypes) {
  sg::Registry registry;
  const auto stages = hp::loadAllStages(registry);
  std::map<std::string, sg::ref_ptr<hp::Stage>> byName;
  for (const auto& s : stages)
    byName[s->name()] = s;
  // Sorted by name, each name once.
  for (std::size_t n = 1; n < stages.size(); ++n)
    EXPECT_LT(stages[n - 1]->name(), stages[n]->name());
  for (const char* name : {"dicom", "levelset", "scene", "surface", "volume"})
    ASSERT_TRUE(byName.count(name)) << name;
  EXPECT_TRUE(byName["dicom"]->inputs().empty());
  EXPECT_EQ(byName["levelset"]->inputs(), std::vector<hp::DataType>{hp::DataType::ImageVolume});
  EXPECT_EQ(byName["levelset"]->output(), hp::DataType::LabelVolume);
  EXPECT_EQ(byName["surface"]->output(), hp::DataType::SurfaceMesh);
  EXPECT_EQ(byName["scene"]->inputs(),
            (std::vector<hp::DataType>{hp::DataType::SurfaceMesh, hp::DataType::TextureSet}));
  EXPECT_EQ(byName["scene"]->output(), hp::DataType::Scene);
  for (const auto& s : stages) {
    EXPECT_FALSE(s->description().empty()) << s->name();
    for (const auto& p : s->parameters())
      EXPECT_FALSE(p.help.empty()) << s->name() << p.name;
  }
}

TEST(StageRegistry, UnknownStageListsTheKnownOnes) {
  sg::Registry registry;
  auto loaded = hp::loadStage(registry, "levelsett");
  ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(loaded));
  const auto message = std::get<sg::Diagnostic>(loaded).message;
  EXPECT_NE(message.find("levelsett"), std::string::npos) << message;
  EXPECT_NE(message.find("surface"), std::string::npos) << message;
}

TEST(StageRunner, TypeCheckRefusesABadChainNamingStageAndTypes) {
  sg::Registry registry;
  auto error = hp::checkChain({stage(registry, "dicom"), stage(registry, "surface")}, {});
  ASSERT_TRUE(error);
  EXPECT_NE(error->message.find("'surface'"), std::string::npos) << error->message;
  EXPECT_NE(error->message.find("LabelVolume"), std::string::npos) << error->message;
  EXPECT_NE(error->message.find("ImageVolume"), std::string::npos) << error->message;
  EXPECT_TRUE(hp::checkChain({stage(registry, "levelset")}, {}));  // nothing feeds it
  EXPECT_FALSE(hp::checkChain({stage(registry, "levelset"), stage(registry, "surface")},
                              hp::DataType::ImageVolume));
}

TEST(StageRunner, BadChainRunsNoStage) {
  sg::Registry registry;
  SilentObserver observer;
  auto outcome = hp::runChain({stage(registry, "dicom"), stage(registry, "surface")},
                              {{{"folder", "/nonexistent"}}, {}}, {}, observer);
  EXPECT_FALSE(outcome.ok());
  EXPECT_TRUE(observer.started.empty());
}

TEST(StageRunner, UnknownOrMissingParameterIsRefusedBeforeRunning) {
  sg::Registry registry;
  SilentObserver observer;
  auto chain = std::vector{stage(registry, "levelset"), stage(registry, "surface")};
  hp::VolumeGeometry g;
  g.dims = {8, 8, 8};
  auto image = hp::ImageVolume::create(g, 1.0f);
  auto outcome =
      hp::runChain(chain, {{{"lower", "0"}, {"upper", "2"}, {"seeds", "4,4,4"}}, {{"iso", "0.5"}}},
                   image, observer);
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.error->message.find("'iso'"), std::string::npos);
  EXPECT_TRUE(observer.started.empty());
  outcome = hp::runChain(chain, {{{"lower", "0"}, {"seeds", "4,4,4"}}, {}}, image, observer);
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.error->message.find("'upper'"), std::string::npos);
}

TEST(StageRunner, RunsASyntheticChainWithCountsAndTimes) {
  sg::Registry registry;
  SilentObserver observer;
  hp::VolumeGeometry g;
  g.dims = {32, 32, 32};
  auto image = hp::ImageVolume::create(g, 0.0f);
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) {
        const double r = glm::length(glm::dvec3(i - 16, j - 16, (k - 16) * 1.5));
        image->at(i, j, k) = r < 10 ? 100.0f : 0.0f;
      }
  auto outcome = hp::runChain(
      {stage(registry, "levelset"), stage(registry, "surface")},
      {{{"lower", "50"}, {"upper", "150"}, {"seeds", "16,16,16;14,16,16;18,16,16"}}, {}}, image,
      observer);
  ASSERT_TRUE(outcome.ok()) << outcome.error->format();
  EXPECT_EQ(observer.started, (std::vector<std::string>{"levelset", "surface"}));
  ASSERT_EQ(outcome.outputs.size(), 2u);
  auto* mask = dynamic_cast<hp::LabelVolume*>(outcome.outputs[0].get());
  ASSERT_TRUE(mask);
  EXPECT_EQ(mask->at(16, 16, 16), 1);
  EXPECT_EQ(mask->at(1, 1, 1), 0);
  ASSERT_EQ(outcome.stages.size(), 2u);
  EXPECT_GT(outcome.totalMs, 0.0);
  EXPECT_EQ(outcome.stages[1].name, "surface");
  EXPECT_EQ(outcome.stages[1].parameters.at("iso_value"), "0.5");  // the default, filled in
  bool triangles = false;
  for (const auto& [key, value] : outcome.stages[1].counts)
    triangles |= key == "triangles" && value > 0;
  EXPECT_TRUE(triangles);
}

TEST(StageParameters, ParsersAreStrict) {
  EXPECT_EQ(hp::parseInt(" 12 "), 12);
  EXPECT_FALSE(hp::parseInt("12abc"));
  EXPECT_FALSE(hp::parseDouble("nan"));
  EXPECT_FALSE(hp::parseDouble(""));
  EXPECT_EQ(hp::parseBool("off"), false);
  EXPECT_FALSE(hp::parseBool("maybe"));
  auto seeds = hp::parseIVec3List("1,2,3;4,5,6");
  ASSERT_TRUE(seeds);
  EXPECT_EQ(seeds->size(), 2u);
  EXPECT_EQ((*seeds)[1], glm::ivec3(4, 5, 6));
  EXPECT_FALSE(hp::parseIVec3List("1,2"));
  EXPECT_FALSE(hp::parseIVec3List("1,2,3,4"));
  EXPECT_FALSE(hp::parseIVec3List("1,2.5,3"));
  EXPECT_TRUE(hp::parseDVec3List("1.5,-2,3e1"));
}
