#include "liver/TruthComparison.h"

#include "liver/ReferenceMask.h"
#include "pipeline/mesh/SurfaceDistance.h"
#include "pipeline/mesh/SurfaceMesh.h"
#include "pipeline/stage/Runner.h"

namespace hes::pipeline {
namespace {

// The stage's own progress is not the job's: only the question whether to stop goes through.
class CancelOnly : public ProgressSink {
 public:
  explicit CancelOnly(const ProgressSink& outer) : outer_(outer) {}
  void progress(double) override {}
  bool cancelled() const override { return outer_.cancelled(); }

 private:
  const ProgressSink& outer_;
};

}  // namespace

double enclosedVolumeMl(const sg::Geometry& geometry) {
  double volume = 0.0;
  for (const auto& set : geometry.primitives) {
    sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      const glm::dvec3 p(geometry.vertices[a]), q(geometry.vertices[b]), r(geometry.vertices[c]);
      volume += glm::dot(p, glm::cross(q, r)) / 6.0;
    });
  }
  return volume / 1000.0;
}

std::variant<nlohmann::json, sg::Diagnostic> compareWithTruth(const sg::Geometry& geometry,
                                                              const std::string& truthPath,
                                                              sg::Registry& registry,
                                                              ProgressSink& progress) {
  auto read = readReferenceMask(truthPath, registry);
  if (auto* error = std::get_if<sg::Diagnostic>(&read)) return *error;
  auto surfaceStage = loadStage(registry, "surface");
  if (auto* error = std::get_if<sg::Diagnostic>(&surfaceStage)) return *error;
  auto& stage = *std::get<sg::ref_ptr<Stage>>(surfaceStage);
  auto values = stage.resolve({});
  if (auto* error = std::get_if<sg::Diagnostic>(&values)) return *error;
  CancelOnly quiet(progress);
  StageResult result = stage.run({std::get<sg::ref_ptr<LabelVolume>>(read)},
                                 std::get<ParameterValues>(values), quiet);
  if (result.error) return *result.error;
  const auto& truth = dynamic_cast<const SurfaceMesh&>(*result.output);
  const SurfaceDistance distance = surfaceDistance(geometry, truth.mesh);
  const double truthMl = enclosedVolumeMl(truth.mesh), ml = enclosedVolumeMl(geometry);
  return nlohmann::json{{"file", truthPath},
                        {"mean_distance_mm", distance.mean},
                        {"p95_distance_mm", distance.p95},
                        {"max_distance_mm", distance.max},
                        {"volume_ml", truthMl},
                        {"volume_change_percent", 100.0 * (ml - truthMl) / truthMl}};
}

}  // namespace hes::pipeline
