// The surface stage: marching cubes on a mask, optionally smoothed first, in patient mm.
#include "SurfaceExtraction.h"
#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/Stage.h"
#include "sg/io/Plugin.h"

namespace hes::pipeline {
namespace {

class SurfaceStage : public Stage {
 public:
  std::string name() const override { return "surface"; }
  std::string description() const override {
    return "marching cubes on a mask: a closed, outward surface in patient millimetres";
  }
  std::vector<DataType> inputs() const override { return {DataType::LabelVolume}; }
  DataType output() const override { return DataType::SurfaceMesh; }
  std::vector<ParameterSpec> parameters() const override {
    return {{"smoothing_sigma_mm", ParameterType::Double, "0",
             "Gaussian smoothing of the mask before extraction, mm (0: none)"},
            {"iso_value", ParameterType::Double, "0.5",
             "level of the (smoothed) 0/1 mask the surface follows, in (0, 1)"}};
  }
  StageResult run(const StageInputs& inputs, const ParameterValues& values,
                  ProgressSink& progress) override {
    StageResult result;
    try {
      const auto* mask =
          inputs.size() == 1 ? dynamic_cast<const LabelVolume*>(inputs[0].get()) : nullptr;
      if (!mask) {
        result.error = sg::Diagnostic::inFile("surface", "needs one LabelVolume as input");
        return result;
      }
      SurfaceOptions options;
      auto sigma = parseDouble(values.at("smoothing_sigma_mm"));
      auto iso = parseDouble(values.at("iso_value"));
      if (!sigma || !iso) {
        result.error = sg::Diagnostic::inFile(
            "surface", std::string("parameter '") + (sigma ? "iso_value" : "smoothing_sigma_mm") +
                           "' is not a number");
        return result;
      }
      options.smoothingSigmaMm = *sigma;
      options.isoValue = *iso;
      progress.progress(0.0);
      auto extracted = extractSurface(*mask, options);
      if (auto* error = std::get_if<sg::Diagnostic>(&extracted)) {
        result.error = *error;
        return result;
      }
      auto mesh = std::get<sg::ref_ptr<SurfaceMesh>>(extracted);
      result.counts = {{"vertices", double(mesh->mesh.n_vertices())},
                       {"triangles", double(mesh->mesh.n_faces())}};
      result.output = mesh;
      progress.progress(1.0);
    } catch (const std::exception& e) {
      result.error = sg::Diagnostic::inFile("surface", e.what());
    }
    return result;
  }
};

}  // namespace
}  // namespace hes::pipeline

HES_PLUGIN(HES_PLUGIN_STAGE, "surface", "surface", "marching cubes surface of a mask",
           hes::pipeline::SurfaceStage)
