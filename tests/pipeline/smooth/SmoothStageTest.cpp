// The smooth stage through its plugin: loaded by name, run in a chain on a mesh, its figures in
// the record, and bad parameters refused by name.
#include <gtest/gtest.h>

#include "SmoothTestMeshes.h"
#include "TestShapes.h"
#include "pipeline/stage/Runner.h"

namespace hp = hes::pipeline;

namespace {

class Quiet : public hp::RunObserver {
 public:
  void stageStarted(std::size_t, std::size_t, const std::string&) override {}
  void stageFinished(std::size_t, const std::string&, double, bool) override {}
};

sg::ref_ptr<hp::Stage> smoothStage(sg::Registry& registry) {
  auto stage = hp::loadStage(registry, "smooth");
  if (auto* d = std::get_if<sg::Diagnostic>(&stage)) {
    ADD_FAILURE() << d->format();
    return {};
  }
  return std::get<sg::ref_ptr<hp::Stage>>(stage);
}

double count(const hp::StageRecord& record, const std::string& name) {
  for (const auto& [key, value] : record.counts) {
    if (key == name) return value;
  }
  ADD_FAILURE() << "no count " << name;
  return NAN;
}

}  // namespace

TEST(SmoothStage, DescribesItselfAndItsParameters) {
  sg::Registry registry;
  auto stage = smoothStage(registry);
  ASSERT_TRUE(stage);
  EXPECT_EQ(stage->name(), "smooth");
  EXPECT_EQ(stage->inputs(), std::vector<hp::DataType>{hp::DataType::SurfaceMesh});
  EXPECT_EQ(stage->output(), hp::DataType::SurfaceMesh);
  std::vector<std::string> names;
  for (const auto& p : stage->parameters()) {
    names.push_back(p.name);
    EXPECT_FALSE(p.help.empty()) << p.name;
    EXPECT_FALSE(p.defaultText.empty()) << p.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"rounds", "relaxation", "weights", "method",
                                             "taubin_mu", "delaunay_flips"}));
  auto resolved = stage->resolve({});
  ASSERT_TRUE(std::holds_alternative<hp::ParameterValues>(resolved));
  EXPECT_EQ(std::get<hp::ParameterValues>(resolved).at("rounds"), "25");
}

TEST(SmoothStage, SmoothsAMeshInAChainAndReportsItsFigures) {
  sg::Registry registry;
  auto stage = smoothStage(registry);
  ASSERT_TRUE(stage);
  auto sphere = hes_test::marchingCubesSphere(10.0, 1.0);
  ASSERT_TRUE(sphere);
  const hp::TriMesh original = sphere->mesh;
  Quiet quiet;

  for (const std::string method : {"laplacian", "taubin"}) {
    auto outcome = hp::runChain({stage}, {{{"method", method}}}, sphere, quiet);
    ASSERT_TRUE(outcome.ok()) << outcome.error->format();
    const auto* out = dynamic_cast<const hp::SurfaceMesh*>(outcome.outputs.at(0).get());
    ASSERT_NE(out, nullptr);
    EXPECT_NE(out, sphere.get()) << "the input is kept as it was";
    const auto& record = outcome.stages.at(0);
    EXPECT_EQ(count(record, "rounds"), 25.0);
    EXPECT_GT(count(record, "flips"), 0.0);
    const auto stats = hes_test::measure(out->mesh);
    EXPECT_NEAR(count(record, "volume_after_ml"), stats.signedVolume / 1000.0, 1e-9);
    const double before = count(record, "volume_before_ml");
    EXPECT_NEAR(before, hes_test::measure(original).signedVolume / 1000.0, 1e-9);
    EXPECT_NEAR(count(record, "volume_change_percent"),
                100.0 * (count(record, "volume_after_ml") - before) / before, 1e-9);
    EXPECT_GT(count(record, "min_angle_after_deg"), count(record, "min_angle_before_deg"));
    EXPECT_EQ(stats.boundaryEdges, 0u);
    EXPECT_EQ(stats.faces, original.n_faces());
  }
  // The input mesh is untouched.
  for (auto v : original.vertices())
    ASSERT_EQ(sphere->mesh.point(v), original.point(v));
}

TEST(SmoothStage, RefusesBadParametersByName) {
  sg::Registry registry;
  auto stage = smoothStage(registry);
  ASSERT_TRUE(stage);
  auto sphere = hes_test::marchingCubesSphere(5.0, 0.0);
  ASSERT_TRUE(sphere);
  Quiet quiet;
  const std::vector<std::pair<hp::ParameterValues, std::string>> bad = {
      {{{"rounds", "-1"}}, "rounds"},
      {{{"rounds", "many"}}, "rounds"},
      {{{"relaxation", "0"}}, "relaxation"},
      {{{"relaxation", "1.5"}}, "relaxation"},
      {{{"relaxation", "nan"}}, "relaxation"},
      {{{"weights", "gaussian"}}, "weights"},
      {{{"method", "bilateral"}}, "method"},
      {{{"method", "taubin"}, {"taubin_mu", "0.3"}}, "taubin_mu"},
      {{{"delaunay_flips", "maybe"}}, "delaunay_flips"},
      {{{"round", "3"}}, "round"},
  };
  for (const auto& [values, word] : bad) {
    auto outcome = hp::runChain({stage}, {values}, sphere, quiet);
    ASSERT_FALSE(outcome.ok()) << word;
    EXPECT_NE(outcome.error->format().find(word), std::string::npos) << outcome.error->format();
  }
}

TEST(SmoothStage, RefusesAMissingOrEmptyMesh) {
  sg::Registry registry;
  auto stage = smoothStage(registry);
  ASSERT_TRUE(stage);
  auto values = std::get<hp::ParameterValues>(stage->resolve({}));
  Quiet quiet;
  auto result = stage->run({}, values, quiet);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error->format().find("SurfaceMesh"), std::string::npos);
  result = stage->run({hp::SurfaceMesh::create()}, values, quiet);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error->format().find("no triangles"), std::string::npos);
}

TEST(SmoothStage, WarnsOfAnUnstableTaubinPair) {
  sg::Registry registry;
  auto stage = smoothStage(registry);
  ASSERT_TRUE(stage);
  auto sphere = hes_test::marchingCubesSphere(5.0, 0.0);
  ASSERT_TRUE(sphere);
  Quiet quiet;
  auto outcome = hp::runChain(
      {stage},
      {{{"method", "taubin"}, {"relaxation", "0.9"}, {"taubin_mu", "-0.95"}, {"rounds", "2"}}},
      sphere, quiet);
  ASSERT_TRUE(outcome.ok()) << outcome.error->format();
  ASSERT_EQ(outcome.warnings.size(), 1u);
  EXPECT_NE(outcome.warnings[0].format().find("taubin"), std::string::npos);
  outcome = hp::runChain({stage}, {{{"method", "taubin"}}}, sphere, quiet);
  ASSERT_TRUE(outcome.ok());
  EXPECT_TRUE(outcome.warnings.empty()) << "0.5 / -0.53 is stable";
}
