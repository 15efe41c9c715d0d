// The scene stage: the textured liver as a scene graph, ready for the viewer and the haptics.
#include <string>

#include "LiverScene.h"
#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/Stage.h"
#include "sg/io/Plugin.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/TissuePresets.h"

namespace hes::pipeline {
namespace {

sg::Diagnostic problem(const std::string& message) {
  return sg::Diagnostic::inFile("scene", message);
}

class SceneStage : public Stage {
 public:
  std::string name() const override { return "scene"; }
  std::string description() const override {
    return "the textured liver as a scene graph: haptic node, smooth normals, tangents, "
           "Cook-Torrance state";
  }
  std::vector<DataType> inputs() const override {
    return {DataType::SurfaceMesh, DataType::TextureSet};
  }
  DataType output() const override { return DataType::Scene; }
  std::vector<ParameterSpec> parameters() const override {
    std::string presets;
    for (const auto& p : sg::tissuePresets())
      presets += (presets.empty() ? "" : ", ") + p.name + " " +
                 std::to_string(p.youngsModulusKPa).substr(0, 4) + " kPa";
    return {{"health", ParameterType::String, "F0",
             "fibrosis stage whose stiffness the haptic node gets (" + presets + ")"},
            {"stiffness_kpa", ParameterType::Double, "0",
             "the patient's measured Young's modulus in kPa (transient elastography); 0: use "
             "'health'"},
            {"shear_kpa", ParameterType::Double, "0",
             "the patient's MR elastography shear modulus in kPa (E = 3 G); 0: not given"},
            {"fresnel", ParameterType::Double, "0.09",
             "f_lambda, Schlick's reflectance at normal incidence (Table 1)"},
            {"roughness", ParameterType::Double, "0.03", "m, Beckmann roughness (Table 1)"},
            {"diffuse_fraction", ParameterType::Double, "0.25",
             "k, fraction of diffuse light (Table 1)"},
            {"ambient", ParameterType::Double, "0.08", "ambient term of equation (15), 0..1"}};
  }
  StageResult run(const StageInputs& inputs, const ParameterValues& values,
                  ProgressSink& progress) override {
    StageResult result;
    try {
      const auto* mesh =
          inputs.size() == 2 ? dynamic_cast<const SurfaceMesh*>(inputs[0].get()) : nullptr;
      const auto* textures =
          inputs.size() == 2 ? dynamic_cast<const TextureSet*>(inputs[1].get()) : nullptr;
      if (!mesh || !textures) {
        result.error = problem("needs a SurfaceMesh with texture coordinates and a TextureSet");
        return result;
      }
      LiverSceneOptions options;
      const auto number = [&](const char* key, double low, double high) -> std::optional<double> {
        const auto v = parseDouble(values.at(key));
        if (!v || *v < low || *v > high) {
          result.error = problem(std::string("parameter '") + key + "' must be a number in [" +
                                 std::to_string(low) + ", " + std::to_string(high) + "]");
          return std::nullopt;
        }
        return v;
      };
      const auto stiffness = number("stiffness_kpa", 0.0, 1000.0);
      const auto shear = number("shear_kpa", 0.0, 1000.0);
      const auto fresnel = number("fresnel", 0.0, 1.0);
      const auto roughness = number("roughness", 1e-4, 1.0);
      const auto diffuse = number("diffuse_fraction", 0.0, 1.0);
      const auto ambient = number("ambient", 0.0, 1.0);
      if (result.error) return result;
      const auto preset = sg::findTissuePreset(values.at("health"));
      if (!preset) {
        result.error = problem("unknown health preset '" + values.at("health") + "'");
        return result;
      }
      double kPa = preset->youngsModulusKPa;
      if (*shear > 0.0) kPa = sg::youngsModulusFromShearKPa(*shear);
      if (*stiffness > 0.0) kPa = *stiffness;
      options.material = sg::tissueMaterial(kPa);
      options.fresnel = float(*fresnel);
      options.roughness = float(*roughness);
      options.diffuseFraction = float(*diffuse);
      options.ambient = float(*ambient);
      progress.progress(0.0);
      auto built = buildLiverScene(*mesh, *textures, options);
      if (auto* error = std::get_if<sg::Diagnostic>(&built)) {
        result.error = *error;
        return result;
      }
      auto root = std::get<sg::ref_ptr<sg::Group>>(built);
      const auto* haptic = dynamic_cast<const sg::Group*>(root->children.front().get());
      const auto* geometry = dynamic_cast<const sg::Geometry*>(haptic->children.front().get());
      result.counts = {
          {"vertices", double(geometry->vertices.size())},
          {"triangles", double(geometry->triangleCount())},
          {"split_vertices", double(geometry->vertices.size()) - double(mesh->mesh.n_vertices())},
          {"youngs_modulus_kpa", kPa}};
      result.output = root;
      progress.progress(1.0);
    } catch (const std::exception& e) {
      result.error = problem(e.what());
    }
    return result;
  }
};

}  // namespace
}  // namespace hes::pipeline

HES_PLUGIN(HES_PLUGIN_STAGE, "scene", "scene", "the textured liver as a scene graph",
           hes::pipeline::SceneStage)
