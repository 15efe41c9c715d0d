// The uv stage plugin: loaded by name, counts for the run report, bad inputs refused clearly.
#include <gtest/gtest.h>

#include <cmath>

#include "IcoSphere.h"
#include "TextureCoordinates.h"
#include "pipeline/stage/Runner.h"
#include "pipeline/volume/Volume.h"

namespace hp = hes::pipeline;

namespace {

class NoProgress : public hp::ProgressSink {
 public:
  void progress(double) override {}
};

sg::ref_ptr<hp::SurfaceMesh> wrap(hp::TriMesh mesh) {
  auto s = hp::SurfaceMesh::create();
  s->mesh = std::move(mesh);
  return s;
}

sg::ref_ptr<hp::Stage> uvStage() {
  static sg::Registry registry;
  auto stage = hp::loadStage(registry, "uv");
  if (auto* error = std::get_if<sg::Diagnostic>(&stage)) ADD_FAILURE() << error->format();
  return std::holds_alternative<sg::ref_ptr<hp::Stage>>(stage)
             ? std::get<sg::ref_ptr<hp::Stage>>(stage)
             : sg::ref_ptr<hp::Stage>();
}

hp::StageResult runUv(const hp::StageInputs& inputs, hp::ParameterValues values = {}) {
  auto stage = uvStage();
  if (!stage) return {};
  auto resolved = stage->resolve(values);
  if (auto* error = std::get_if<sg::Diagnostic>(&resolved)) {
    hp::StageResult r;
    r.error = *error;
    return r;
  }
  NoProgress quiet;
  return stage->run(inputs, std::get<hp::ParameterValues>(resolved), quiet);
}

double count(const hp::StageResult& r, const std::string& name) {
  for (const auto& [key, value] : r.counts)
    if (key == name) return value;
  ADD_FAILURE() << "no count " << name;
  return std::nan("");
}

const hp::TriMesh& hpm() {
  static const hp::TriMesh m = hes_test::icoSphere(4, 40.0, 0.01, 3);
  return m;
}
const hp::TriMesh& lpm() {
  static const hp::TriMesh m =
      hes_test::icoSphere(2, 40.5, 0.0, 1, hes_test::rotation({1.0, 0.2, 0.4}, 0.5));
  return m;
}

}  // namespace

TEST(UvStage, TexturesTheHpmAndReportsTheFigures) {
  auto stage = uvStage();
  ASSERT_TRUE(stage);
  EXPECT_EQ(stage->inputs().size(), 2u);
  for (const char* method : {"rays", "paper"}) {
    auto result = runUv({wrap(hpm()), wrap(lpm())}, {{"method", method}});
    ASSERT_TRUE(result.ok()) << result.error->format();
    const auto* out = dynamic_cast<const hp::SurfaceMesh*>(result.output.get());
    ASSERT_NE(out, nullptr);
    EXPECT_TRUE(out->mesh.has_halfedge_texcoords2D());
    EXPECT_TRUE(out->mesh.has_vertex_texcoords2D());
    EXPECT_EQ(count(result, "hpm_triangles"), 5120.0);
    EXPECT_EQ(count(result, "lpm_triangles"), 320.0);
    EXPECT_GT(count(result, "lpm_edge_crossings"), 100.0);
    EXPECT_GE(count(result, "ms"), 0.0);
    EXPECT_GE(count(result, "stretch_median"), 1.0);
    if (std::string(method) == "rays") {
      EXPECT_EQ(count(result, "degenerate_uv_triangles"), 0.0);
      // At most one fine edge at each of the coarse icosphere's 12 five-valent vertices.
      EXPECT_LE(count(result, "seam_discontinuities"), 12.0);
      EXPECT_LT(count(result, "stretch_p95"), 2.0);
    }
  }
  // The input is not changed: the stage textures a copy.
  EXPECT_FALSE(hpm().has_halfedge_texcoords2D());
}

TEST(UvStage, OffsetAndCornerModeCanBeGiven) {
  auto automatic = runUv({wrap(hpm()), wrap(lpm())});
  auto given = runUv({wrap(hpm()), wrap(lpm())}, {{"offset_mm", "5"}});
  ASSERT_TRUE(automatic.ok() && given.ok());
  EXPECT_EQ(count(given, "offset_mm"), 5.0);
  EXPECT_EQ(count(given, "degenerate_uv_triangles"), 0.0);
  EXPECT_LE(count(given, "seam_discontinuities"), 12.0);
  auto projected = runUv({wrap(hpm()), wrap(lpm())}, {{"corners", "project"}});
  ASSERT_TRUE(projected.ok());
  EXPECT_GT(count(projected, "seam_discontinuities"), 100.0);
  EXPECT_EQ(count(projected, "degenerate_uv_triangles"), 0.0);
}

TEST(UvStage, RefusesBadInputsClearly) {
  auto expectError = [](const hp::StageResult& r, const std::string& words) {
    ASSERT_FALSE(r.ok());
    ASSERT_TRUE(r.error);
    EXPECT_NE(r.error->format().find(words), std::string::npos) << r.error->format();
  };
  expectError(runUv({wrap(hpm())}), "the LPM is missing");
  expectError(runUv({wrap(hpm()), hp::ImageVolume::create(hp::VolumeGeometry{}, 0.0f)}),
              "the LPM is missing or not a mesh");
  expectError(runUv({wrap(hp::TriMesh()), wrap(lpm())}), "HPM) has no triangles");
  expectError(runUv({wrap(hpm()), wrap(hp::TriMesh())}), "LPM) has no triangles");
  expectError(runUv({wrap(hpm()), wrap(hes_test::icoSphere(2, 40.0, 0.0, 1, glm::dmat3(1.0),
                                                           {500.0, 0.0, 0.0}))}),
              "not a decimation of the same surface");
  hp::TriMesh nan = lpm();
  nan.set_point(nan.vertex_handle(3), {std::nan(""), 0.0, 0.0});
  expectError(runUv({wrap(hpm()), wrap(nan)}), "LPM has non-finite");
  expectError(runUv({wrap(hpm()), wrap(lpm())}, {{"method", "magic"}}), "expected rays or paper");
  expectError(runUv({wrap(hpm()), wrap(lpm())}, {{"offset_mm", "-1"}}), "offset_mm");
  expectError(runUv({wrap(hpm()), wrap(lpm())}, {{"corners", "x"}}), "expected unfold or project");
  expectError(runUv({wrap(hpm()), wrap(lpm())}, {{"offst_mm", "1"}}), "offst_mm");
}
