// The decimate stage plugin: loaded by name, its parameters declared with defaults and help,
// its counts reported, bad parameters and inputs refused with a message naming them.
#include <gtest/gtest.h>

#include "DecimateTestMeshes.h"
#include "TestShapes.h"
#include "pipeline/stage/Runner.h"

namespace hp = hes::pipeline;

namespace {

class Quiet : public hp::RunObserver {
 public:
  void stageStarted(std::size_t, std::size_t, const std::string&) override {}
  void stageFinished(std::size_t, const std::string&, double, bool) override {}
  void progress(double f) override { last = f; }
  double last = -1.0;
};

sg::ref_ptr<hp::Stage> decimateStage() {
  sg::Registry registry;
  auto stage = hp::loadStage(registry, "decimate");
  if (auto* d = std::get_if<sg::Diagnostic>(&stage)) {
    ADD_FAILURE() << d->format();
    return sg::ref_ptr<hp::Stage>();
  }
  return std::get<sg::ref_ptr<hp::Stage>>(stage);
}

sg::ref_ptr<hp::SurfaceMesh> sphere() {
  const glm::dvec3 c{-40.0 + 15.3, 12.5 + 14.9, 300.0 + 15.1};
  return hes_test::marchingCubesShape(
      {32, 32, 32}, 1.0, [&](const glm::dvec3& p) { return glm::length(p - c) <= 11.0; });
}

double count(const hp::StageResult& result, const std::string& name) {
  for (const auto& [key, value] : result.counts) {
    if (key == name) return value;
  }
  ADD_FAILURE() << "no count " << name;
  return -1.0;
}

std::string refusal(hp::Stage& stage, const sg::ref_ptr<sg::Object>& input,
                    const hp::ParameterValues& values) {
  Quiet quiet;
  auto result = stage.run({input}, values, quiet);
  EXPECT_FALSE(result.output);
  return result.error ? result.error->format() : "no error";
}

}  // namespace

TEST(DecimateStage, DeclaresItsParametersWithDefaultsAndHelp) {
  auto stage = decimateStage();
  ASSERT_TRUE(stage);
  EXPECT_EQ(stage->name(), "decimate");
  EXPECT_EQ(stage->inputs(), std::vector<hp::DataType>{hp::DataType::SurfaceMesh});
  EXPECT_EQ(stage->output(), hp::DataType::SurfaceMesh);
  const auto specs = stage->parameters();
  ASSERT_EQ(specs.size(), 3u);
  EXPECT_EQ(specs[0].name, "triangles");
  EXPECT_EQ(specs[0].type, hp::ParameterType::Int);
  EXPECT_EQ(specs[0].defaultText, "12000");
  EXPECT_EQ(specs[1].name, "method");
  EXPECT_EQ(specs[1].type, hp::ParameterType::String);
  EXPECT_EQ(specs[1].defaultText, "edge-length");
  EXPECT_EQ(specs[2].name, "relax");
  EXPECT_EQ(specs[2].type, hp::ParameterType::Int);
  EXPECT_EQ(specs[2].defaultText, "0") << "the HPM and the paper's method stay unrelaxed";
  for (const auto& spec : specs)
    EXPECT_GT(spec.help.size(), 20u) << spec.name;
  EXPECT_NE(specs[1].help.find("quadric"), std::string::npos);

  auto resolved = stage->resolve({{"method", "quadric"}});
  ASSERT_TRUE(std::holds_alternative<hp::ParameterValues>(resolved));
  EXPECT_EQ(std::get<hp::ParameterValues>(resolved).at("triangles"), "12000");
  auto typo = stage->resolve({{"triangels", "750"}});
  ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(typo));
  EXPECT_NE(std::get<sg::Diagnostic>(typo).format().find("triangels"), std::string::npos);
}

TEST(DecimateStage, DecimatesACopyAndReportsItsCounts) {
  auto stage = decimateStage();
  ASSERT_TRUE(stage);
  const auto input = sphere();
  ASSERT_TRUE(input);
  const std::size_t faces = input->mesh.n_faces();
  for (const char* method : {"edge-length", "quadric"}) {
    Quiet quiet;
    auto result = stage->run({input}, {{"triangles", "750"}, {"method", method}}, quiet);
    ASSERT_TRUE(result.ok()) << result.error->format();
    const auto* mesh = dynamic_cast<const hp::SurfaceMesh*>(result.output.get());
    ASSERT_NE(mesh, nullptr);
    EXPECT_EQ(mesh->mesh.n_faces(), 750u);
    EXPECT_EQ(hes_test::measure(mesh->mesh).boundaryEdges, 0u);
    EXPECT_EQ(input->mesh.n_faces(), faces) << "the input is left as it was";
    EXPECT_EQ(count(result, "triangles_in"), double(faces));
    EXPECT_EQ(count(result, "triangles_out"), 750.0);
    EXPECT_EQ(count(result, "collapses"), double((faces - 750) / 2));
    EXPECT_GE(count(result, "rejected_collapses"), 0.0);
    EXPECT_LT(std::abs(count(result, "volume_change_percent")), 3.0);
    EXPECT_EQ(quiet.last, 1.0);
  }
}

TEST(DecimateStage, RelaxesOnRequestAndReportsIt) {
  auto stage = decimateStage();
  ASSERT_TRUE(stage);
  const auto input = sphere();
  ASSERT_TRUE(input);
  Quiet quiet;
  auto plain = stage->run({input}, {{"triangles", "300"}}, quiet);
  ASSERT_TRUE(plain.ok()) << plain.error->format();
  for (const auto& [key, value] : plain.counts)
    EXPECT_EQ(key.find("relax"), std::string::npos) << key;
  auto relaxed = stage->run({input}, {{"triangles", "300"}, {"relax", "6"}}, quiet);
  ASSERT_TRUE(relaxed.ok()) << relaxed.error->format();
  const auto* mesh = dynamic_cast<const hp::SurfaceMesh*>(relaxed.output.get());
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(mesh->mesh.n_faces(), 300u);
  EXPECT_EQ(hes_test::measure(mesh->mesh).boundaryEdges, 0u);
  EXPECT_EQ(count(relaxed, "triangles_out"), 300.0);
  EXPECT_GT(count(relaxed, "relax_min_angle_after"), count(relaxed, "relax_min_angle_before"));
  EXPECT_GE(count(relaxed, "relax_flips"), 0.0);
  EXPECT_LT(count(relaxed, "relax_max_distance_mm"), 1e-6);
  EXPECT_GT(count(relaxed, "relax_ms"), 0.0);
  EXPECT_GT(count(relaxed, "relax_volume_change_percent"), 0.0) << "back onto the sphere";
}

TEST(DecimateStage, RunsInAChainWithItsDefaults) {
  auto stage = decimateStage();
  ASSERT_TRUE(stage);
  const auto input = sphere();
  ASSERT_TRUE(input);
  Quiet quiet;
  // The sphere has fewer than the default 12000: the chain must fail, naming the stage.
  auto outcome = hp::runChain({stage}, {{}}, input, quiet);
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.error->format().find("12000"), std::string::npos) << outcome.error->format();
  outcome = hp::runChain({stage}, {{{"triangles", "1000"}}}, input, quiet);
  ASSERT_TRUE(outcome.ok()) << outcome.error->format();
  EXPECT_EQ(dynamic_cast<const hp::SurfaceMesh*>(outcome.outputs.at(0).get())->mesh.n_faces(),
            1000u);
}

TEST(DecimateStage, RefusesBadParametersAndInputsByName) {
  auto stage = decimateStage();
  ASSERT_TRUE(stage);
  const auto input = sphere();
  ASSERT_TRUE(input);
  const sg::ref_ptr<sg::Object> object = input;
  std::string message = refusal(*stage, object, {{"triangles", "12abc"}, {"method", "quadric"}});
  EXPECT_NE(message.find("parameter 'triangles'"), std::string::npos) << message;
  EXPECT_NE(message.find("12abc"), std::string::npos) << message;
  message = refusal(*stage, object, {{"triangles", "-4"}, {"method", "quadric"}});
  EXPECT_NE(message.find("positive"), std::string::npos) << message;
  message = refusal(*stage, object, {{"triangles", "751"}, {"method", "quadric"}});
  EXPECT_NE(message.find("even"), std::string::npos) << message;
  message = refusal(*stage, object, {{"triangles", "750"}, {"method", "garland"}});
  EXPECT_NE(message.find("parameter 'method' must be 'edge-length' or 'quadric', not 'garland'"),
            std::string::npos)
      << message;
  message = refusal(*stage, object, {{"triangles", "750"}, {"relax", "-1"}});
  EXPECT_NE(message.find("parameter 'relax'"), std::string::npos) << message;
  message = refusal(*stage, object, {{"triangles", "750"}, {"relax", "many"}});
  EXPECT_NE(message.find("'many'"), std::string::npos) << message;
  message = refusal(*stage, hp::LabelVolume::create(hp::VolumeGeometry{}, std::uint8_t(0)),
                    {{"triangles", "750"}, {"method", "quadric"}});
  EXPECT_NE(message.find("needs one SurfaceMesh"), std::string::npos) << message;
}
