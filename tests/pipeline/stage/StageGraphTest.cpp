// Pipelines whose stages take several inputs or share one (runGraph), with stages made here.
#include <gtest/gtest.h>

#include "pipeline/mesh/SurfaceMesh.h"
#include "pipeline/stage/StageGraph.h"
#include "pipeline/volume/Volume.h"

namespace hp = hes::pipeline;

namespace {

struct Observer : hp::RunObserver {
  std::vector<std::string> finished;
  void stageStarted(std::size_t, std::size_t, const std::string&) override {}
  void stageFinished(std::size_t, const std::string& name, double, bool) override {
    finished.push_back(name);
  }
};

// Makes a mask whose voxel value is its `value` parameter.
class MakeMask : public hp::Stage {
 public:
  std::string name() const override { return "make"; }
  std::string description() const override { return "a 2x2x2 mask"; }
  std::vector<hp::DataType> inputs() const override { return {}; }
  hp::DataType output() const override { return hp::DataType::LabelVolume; }
  std::vector<hp::ParameterSpec> parameters() const override {
    return {{"value", hp::ParameterType::Int, "1", "voxel value"}};
  }
  hp::StageResult run(const hp::StageInputs&, const hp::ParameterValues& values,
                      hp::ProgressSink&) override {
    hp::VolumeGeometry g;
    g.dims = {2, 2, 2};
    hp::StageResult result;
    result.output = hp::LabelVolume::create(g, std::uint8_t(std::stoi(values.at("value"))));
    result.counts = {{"value", std::stod(values.at("value"))}};
    return result;
  }
};

// Adds two masks voxel by voxel; remembers how many owners its inputs had while it ran.
class AddMasks : public hp::Stage {
 public:
  std::string name() const override { return "add"; }
  std::string description() const override { return "the sum of two masks"; }
  std::vector<hp::DataType> inputs() const override {
    return {hp::DataType::LabelVolume, hp::DataType::LabelVolume};
  }
  hp::DataType output() const override { return hp::DataType::LabelVolume; }
  std::vector<hp::ParameterSpec> parameters() const override { return {}; }
  hp::StageResult run(const hp::StageInputs& in, const hp::ParameterValues&,
                      hp::ProgressSink&) override {
    const auto& a = dynamic_cast<const hp::LabelVolume&>(*in.at(0));
    const auto& b = dynamic_cast<const hp::LabelVolume&>(*in.at(1));
    auto sum = hp::LabelVolume::create(a.geometry, std::uint8_t(0));
    for (std::size_t n = 0; n < sum->voxels.size(); ++n)
      sum->voxels[n] = std::uint8_t(a.voxels[n] + b.voxels[n]);
    hp::StageResult result;
    result.output = sum;
    return result;
  }
};

// Claims a mesh but gives a mask: the runner must notice.
class Liar : public hp::Stage {
 public:
  std::string name() const override { return "liar"; }
  std::string description() const override { return "gives the wrong type"; }
  std::vector<hp::DataType> inputs() const override { return {}; }
  hp::DataType output() const override { return hp::DataType::SurfaceMesh; }
  std::vector<hp::ParameterSpec> parameters() const override { return {}; }
  hp::StageResult run(const hp::StageInputs&, const hp::ParameterValues&,
                      hp::ProgressSink&) override {
    hp::StageResult result;
    result.output = hp::LabelVolume::create(hp::VolumeGeometry{}, std::uint8_t(0));
    return result;
  }
};

template <class T>
sg::ref_ptr<hp::Stage> make() {
  return sg::ref_ptr<hp::Stage>(new T);
}

std::uint8_t firstVoxel(const sg::ref_ptr<sg::Object>& object) {
  return dynamic_cast<const hp::LabelVolume&>(*object).voxels.at(0);
}

}  // namespace

TEST(StageGraph, RunsAStageOnTwoEarlierOutputs) {
  std::vector<hp::GraphStep> steps{{make<MakeMask>(), {{"value", "2"}}, {}, "two"},
                                   {make<MakeMask>(), {{"value", "5"}}, {}, "five"},
                                   {make<AddMasks>(), {}, {0, 1}, ""},
                                   {make<AddMasks>(), {}, {2, 0}, "again"}};
  Observer observer;
  const auto outcome = hp::runGraph(steps, observer, true);
  ASSERT_TRUE(outcome.ok()) << outcome.error->format();
  ASSERT_EQ(outcome.outputs.size(), 4u);
  EXPECT_EQ(firstVoxel(outcome.outputs[2]), 7);
  EXPECT_EQ(firstVoxel(outcome.outputs[3]), 9);
  EXPECT_EQ(observer.finished, (std::vector<std::string>{"make", "make", "add", "add"}));
  ASSERT_EQ(outcome.stages.size(), 4u);
  EXPECT_EQ(outcome.stages[1].role, "five");
  EXPECT_EQ(outcome.stages[1].parameters.at("value"), "5");
  const std::string report = hp::reportJson(outcome, "h", {});
  EXPECT_NE(report.find("\"role\": \"five\""), std::string::npos) << report;
}

TEST(StageGraph, LetsGoOfOutputsNoLaterStepReads) {
  std::vector<hp::GraphStep> steps{{make<MakeMask>(), {{"value", "1"}}, {}, ""},
                                   {make<MakeMask>(), {{"value", "3"}}, {}, ""},
                                   {make<AddMasks>(), {}, {0, 1}, ""},
                                   {make<AddMasks>(), {}, {2, 1}, ""}};
  Observer observer;
  const auto outcome = hp::runGraph(steps, observer);
  ASSERT_TRUE(outcome.ok());
  EXPECT_FALSE(outcome.outputs[0]) << "read last by step 3";
  EXPECT_FALSE(outcome.outputs[1]) << "read last by step 4";
  EXPECT_FALSE(outcome.outputs[2]) << "read last by step 4";
  ASSERT_TRUE(outcome.outputs[3]) << "the result stays";
  EXPECT_EQ(firstVoxel(outcome.outputs[3]), 7);
}

TEST(StageGraph, RefusesWrongWiringBeforeRunning) {
  Observer observer;
  // An input from a later step.
  auto outcome =
      hp::runGraph({{make<AddMasks>(), {}, {1, 1}, ""}, {make<MakeMask>(), {}, {}, ""}}, observer);
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.error->format().find("comes after it"), std::string::npos);
  // Too few inputs.
  outcome =
      hp::runGraph({{make<MakeMask>(), {}, {}, ""}, {make<AddMasks>(), {}, {0}, ""}}, observer);
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.error->format().find("takes 2 inputs but is given 1"), std::string::npos);
  // The wrong type.
  outcome = hp::runGraph({{make<Liar>(), {}, {}, ""},
                          {make<MakeMask>(), {}, {}, ""},
                          {make<AddMasks>(), {}, {0, 1}, ""}},
                         observer);
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.error->format().find("needs a LabelVolume as input 1"), std::string::npos)
      << outcome.error->format();
  // An unknown parameter, found before the first stage runs.
  outcome = hp::runGraph(
      {{make<MakeMask>(), {}, {}, ""}, {make<MakeMask>(), {{"valu", "1"}}, {}, ""}}, observer);
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.error->format().find("valu"), std::string::npos);
  EXPECT_TRUE(observer.finished.empty());
}

TEST(StageGraph, NoticesAStageThatGivesTheWrongType) {
  Observer observer;
  const auto outcome = hp::runGraph({{make<Liar>(), {}, {}, ""}}, observer);
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.error->format().find("gave no SurfaceMesh"), std::string::npos);
}
