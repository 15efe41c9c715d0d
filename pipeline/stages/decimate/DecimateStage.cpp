// The decimate stage: edge-collapse decimation of a closed surface to an exact triangle count.
#include <chrono>

#include "EdgeCollapseDecimation.h"
#include "TriangleRelaxation.h"
#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/Stage.h"
#include "sg/io/Plugin.h"

namespace hes::pipeline {
namespace {

class DecimateStage : public Stage {
 public:
  std::string name() const override { return "decimate"; }
  std::string description() const override {
    return "edge-collapse decimation of a closed surface to an exact triangle count, keeping it "
           "closed and manifold with no triangle flipped";
  }
  std::vector<DataType> inputs() const override { return {DataType::SurfaceMesh}; }
  DataType output() const override { return DataType::SurfaceMesh; }
  std::vector<ParameterSpec> parameters() const override {
    return {{"triangles", ParameterType::Int, "12000",
             "triangles in the result, exactly: even, at least 4, at most the input's (the "
             "paper: 12000 for the HPM, 750 for the LPM)"},
            {"method", ParameterType::String, "edge-length",
             "edge-length: shortest edge first, merged at its midpoint (the paper's, as ITK's "
             "SquaredEdgeLengthDecimation); quadric: least Garland-Heckbert quadric error first, "
             "merged where that error is least (keeps the shape closer)"},
            {"relax", ParameterType::Int, "0",
             "rounds of relaxation after decimation toward equilateral triangles: edge flips "
             "toward valence 6 and tangential smoothing, every vertex put back on the input "
             "surface; same count, no fold (0: none; the paper preset gives the LPM 8, since its "
             "triangles' shapes set the texture stretch)"}};
  }
  StageResult run(const StageInputs& inputs, const ParameterValues& values,
                  ProgressSink& progress) override {
    StageResult result;
    try {
      const auto* input =
          inputs.size() == 1 ? dynamic_cast<const SurfaceMesh*>(inputs[0].get()) : nullptr;
      if (!input) {
        result.error = sg::Diagnostic::inFile("decimate", "needs one SurfaceMesh as input");
        return result;
      }
      DecimationOptions options;
      const std::string trianglesText = valueOf(values, "triangles", "12000");
      const auto triangles = parseInt(trianglesText);
      if (!triangles || *triangles <= 0) {
        result.error = sg::Diagnostic::inFile(
            "decimate",
            "parameter 'triangles' must be a positive whole number, not '" + trianglesText + "'");
        return result;
      }
      const std::string methodText = valueOf(values, "method", "edge-length");
      const auto method = parseDecimationMethod(methodText);
      if (!method) {
        result.error = sg::Diagnostic::inFile(
            "decimate",
            "parameter 'method' must be 'edge-length' or 'quadric', not '" + methodText + "'");
        return result;
      }
      const std::string relaxText = valueOf(values, "relax", "0");
      const auto relax = parseInt(relaxText);
      if (!relax || *relax < 0 || *relax > 1000) {
        result.error = sg::Diagnostic::inFile(
            "decimate",
            "parameter 'relax' must be a whole number from 0 to 1000, not '" + relaxText + "'");
        return result;
      }
      options.targetTriangles = std::size_t(*triangles);
      options.method = *method;
      options.progress = [&progress](double f) { progress.progress(f); };
      options.cancelled = [&progress] { return progress.cancelled(); };
      progress.progress(0.0);

      auto output = SurfaceMesh::create();
      output->mesh = input->mesh;  // the input may be shared with the caller
      auto decimated = EdgeCollapseDecimation(options).run(output->mesh);
      if (auto* error = std::get_if<sg::Diagnostic>(&decimated)) {
        result.error = *error;
        return result;
      }
      const auto& report = std::get<DecimationReport>(decimated);
      result.counts = {{"triangles_in", double(report.trianglesIn)},
                       {"triangles_out", double(report.trianglesOut)},
                       {"collapses", double(report.collapses)},
                       {"rejected_collapses", double(report.rejectedCollapses)},
                       {"volume_change_percent", report.volumeChangePercent()}};
      if (*relax > 0) {
        RelaxationOptions relaxOptions;
        relaxOptions.rounds = int(*relax);
        const auto start = std::chrono::steady_clock::now();
        auto relaxed = TriangleRelaxation(relaxOptions).run(output->mesh, input->mesh);
        const std::chrono::duration<double, std::milli> took =
            std::chrono::steady_clock::now() - start;
        if (auto* error = std::get_if<sg::Diagnostic>(&relaxed)) {
          result.error = *error;
          return result;
        }
        const auto& r = std::get<RelaxationReport>(relaxed);
        result.counts.insert(result.counts.end(),
                             {{"relax_flips", double(r.flips)},
                              {"relax_min_angle_before", r.minAngleBefore},
                              {"relax_min_angle_after", r.minAngleAfter},
                              {"relax_max_distance_mm", r.maxDistance},
                              {"relax_volume_change_percent", r.volumeChangePercent()},
                              {"relax_ms", took.count()}});
      }
      result.output = output;
    } catch (const std::exception& e) {
      result.error = sg::Diagnostic::inFile("decimate", e.what());
    }
    return result;
  }

 private:
  // The runner resolves defaults first; a caller that runs the stage directly may leave them out.
  static std::string valueOf(const ParameterValues& values, const std::string& key,
                             const char* fallback) {
    auto it = values.find(key);
    return it != values.end() ? it->second : fallback;
  }
};

}  // namespace
}  // namespace hes::pipeline

HES_PLUGIN(HES_PLUGIN_STAGE, "decimate", "decimate",
           "edge-collapse decimation to an exact triangle count", hes::pipeline::DecimateStage)
