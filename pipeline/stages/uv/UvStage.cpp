// The uv stage: texture coordinates for the fine mesh (HPM) from the coarse one (LPM).
#include "TextureCoordinates.h"
#include "UvMetrics.h"
#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/Stage.h"
#include "sg/io/Plugin.h"

namespace hes::pipeline {
namespace {

class UvStage : public Stage {
 public:
  std::string name() const override { return "uv"; }
  std::string description() const override {
    return "texture coordinates for the HPM: one matching triangular tile per LPM triangle, "
           "projected along the LPM normals";
  }
  std::vector<DataType> inputs() const override {
    return {DataType::SurfaceMesh, DataType::SurfaceMesh};
  }
  DataType output() const override { return DataType::SurfaceMesh; }
  std::vector<ParameterSpec> parameters() const override {
    return {{"method", ParameterType::String, "rays",
             "rays: each HPM triangle takes all three corners from the one LPM triangle a ray "
             "from its centroid hits (seamless); paper: the paper's per-vertex rays against the "
             "triangles of the closest LPM vertex, for comparison"},
            {"offset_mm", ParameterType::Double, "0",
             "ray origins lie this far above the LPM triangle, mm (0: three times the mean "
             "HPM-LPM distance)"},
            {"corners", ParameterType::String, "unfold",
             "rays only. unfold: each corner takes its own vertex's texel, carried into the "
             "face's LPM tile by the tiling's symmetry (seamless); project: each corner's ray "
             "against the face's LPM triangle (the literal construction, seams of ~1% of a tile)"}};
  }
  StageResult run(const StageInputs& inputs, const ParameterValues& values,
                  ProgressSink& progress) override {
    StageResult result;
    try {
      const auto* hpm =
          inputs.size() >= 1 ? dynamic_cast<const SurfaceMesh*>(inputs[0].get()) : nullptr;
      const auto* lpm =
          inputs.size() >= 2 ? dynamic_cast<const SurfaceMesh*>(inputs[1].get()) : nullptr;
      if (inputs.size() != 2 || !hpm || !lpm) {
        result.error = sg::Diagnostic::inFile(
            "uv", std::string("needs two SurfaceMesh inputs, the HPM and the LPM; ") +
                      (!hpm ? "the HPM" : "the LPM") + " is missing or not a mesh");
        return result;
      }
      UvOptions options;
      auto method = values.count("method") ? values.at("method") : std::string("rays");
      if (method == "rays") {
        options.method = UvMethod::Rays;
      } else if (method == "paper") {
        options.method = UvMethod::Paper;
      } else {
        result.error = sg::Diagnostic::inFile(
            "uv", "parameter 'method' is '" + method + "'; expected rays or paper");
        return result;
      }
      auto offset = parseDouble(values.count("offset_mm") ? values.at("offset_mm") : "0");
      if (!offset || *offset < 0.0) {
        result.error = sg::Diagnostic::inFile("uv", "parameter 'offset_mm' is not a number >= 0");
        return result;
      }
      options.offsetMm = *offset;
      auto corners = values.count("corners") ? values.at("corners") : std::string("unfold");
      if (corners != "unfold" && corners != "project") {
        result.error = sg::Diagnostic::inFile(
            "uv", "parameter 'corners' is '" + corners + "'; expected unfold or project");
        return result;
      }
      options.unfoldCorners = corners == "unfold";
      options.cancelled = [&progress] { return progress.cancelled(); };
      progress.progress(0.0);
      auto out = SurfaceMesh::create();
      out->mesh = hpm->mesh;
      auto computed = computeTextureCoordinates(out->mesh, lpm->mesh, options);
      if (auto* error = std::get_if<sg::Diagnostic>(&computed)) {
        result.error = *error;
        return result;
      }
      const auto& report = std::get<UvReport>(computed);
      UvMetrics metrics = measureUv(out->mesh);
      result.counts = {{"hpm_triangles", double(out->mesh.n_faces())},
                       {"lpm_triangles", double(lpm->mesh.n_faces())},
                       {"degenerate_uv_triangles", double(metrics.degenerate)},
                       {"stretch_median", metrics.stretchMedian},
                       {"stretch_p95", metrics.stretchP95},
                       {"seam_discontinuities", double(metrics.seamDiscontinuities)},
                       {"lpm_edge_crossings", double(report.lpmEdgeCrossings)},
                       {"offset_mm", report.offsetMm},
                       // Vertices whose corners differ: a renderer needs one copy per UV.
                       {"uv_split_vertices", double(report.splitVertices)},
                       {"flattened_faces", double(report.flattenedFaces)},
                       {"ms", report.ms}};
      if (metrics.missing > 0)
        result.warnings.push_back(sg::Diagnostic::inFile(
            "uv", std::to_string(metrics.missing) + " HPM triangles got no texture coordinates"));
      result.output = out;
      progress.progress(1.0);
    } catch (const std::exception& e) {
      result.error = sg::Diagnostic::inFile("uv", e.what());
    }
    return result;
  }
};

}  // namespace
}  // namespace hes::pipeline

HES_PLUGIN(HES_PLUGIN_STAGE, "uv", "uv", "texture coordinates of the HPM from LPM tiles",
           hes::pipeline::UvStage)
