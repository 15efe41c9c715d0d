// The texture stage: a generated liver texture and normal map for the uv stage's tiles, or the
// user's own pair.
#include <exception>

#include "LiverTexture.h"
#include "TextureFiles.h"
#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/Stage.h"
#include "sg/io/Plugin.h"

namespace hes::pipeline {
namespace {

class TextureStage : public Stage {
 public:
  std::string name() const override { return "texture"; }
  std::string description() const override {
    return "a liver texture and tangent-space normal map (Voronoi lobules after Neyret) that "
           "repeat and match across every tile edge; or the user's own pair";
  }
  std::vector<DataType> inputs() const override { return {}; }
  DataType output() const override { return DataType::TextureSet; }
  std::vector<ParameterSpec> parameters() const override {
    return {{"width", ParameterType::Int, "1024",
             "texture width in pixels (1 to 8192); the height is sqrt(3) times it"},
            {"seed", ParameterType::Int, "1", "random seed of the pattern"},
            {"lobules", ParameterType::Double, "10",
             "hepatic lobules along a tile (coarse triangle) edge, 1 to 50"},
            {"color_file", ParameterType::String, "",
             "the user's own colour texture instead of the generated one"},
            {"normal_file", ParameterType::String, "",
             "the user's own tangent-space normal map instead of the generated one"}};
  }
  StageResult run(const StageInputs& inputs, const ParameterValues& values,
                  ProgressSink& progress) override {
    StageResult result;
    try {
      if (!inputs.empty() && inputs[0]) {
        result.error = sg::Diagnostic::inFile("texture", "takes no input");
        return result;
      }
      texture::LiverTextureOptions options;
      auto width = parseInt(values.at("width"));
      auto seed = parseInt(values.at("seed"));
      auto lobules = parseDouble(values.at("lobules"));
      const char* bad = !width ? "width" : !seed ? "seed" : !lobules ? "lobules" : nullptr;
      if (bad) {
        result.error =
            sg::Diagnostic::inFile("texture", std::string("parameter '") + bad +
                                                  "' is not a number: '" + values.at(bad) + "'");
        return result;
      }
      options.width = *width;
      options.seed = std::uint64_t(std::int64_t(*seed));
      options.lobulesPerEdge = *lobules;
      if (auto error = texture::LiverTexture::validate(options)) {
        result.error = error;
        return result;
      }
      progress.progress(0.0);
      const std::string colorFile = values.at("color_file");
      const std::string normalFile = values.at("normal_file");
      auto set = TextureSet::create();
      for (int k = 0; k < 2; ++k) {
        const std::string& file = k == 0 ? colorFile : normalFile;
        if (file.empty()) continue;
        auto loaded = texture::loadUserTexture(sg::Registry::instance(), file,
                                               k == 0 ? "colour texture" : "normal map",
                                               k == 0 ? "liver_texture.png" : "liver_normal.png");
        if (auto* error = std::get_if<sg::Diagnostic>(&loaded)) {
          result.error = *error;
          return result;
        }
        auto& image = std::get<texture::LoadedImage>(loaded);
        (k == 0 ? set->color : set->normalMap) = image.image;
        result.warnings.insert(result.warnings.end(), image.warnings.begin(), image.warnings.end());
      }
      double lobuleCount = 0.0;
      if (!set->color || !set->normalMap) {
        texture::LiverTexture generator(options);
        auto made = generator.makeImages();
        lobuleCount = generator.lobules().lobulesPerPeriod();
        if (!set->color) set->color = made->color;
        if (!set->normalMap) set->normalMap = made->normalMap;
        if (!colorFile.empty() || !normalFile.empty())
          result.warnings.push_back(sg::Diagnostic::inFile(
              colorFile.empty() ? normalFile : colorFile,
              std::string("only the ") + (colorFile.empty() ? "normal map" : "colour texture") +
                  " is the user's: the generated " +
                  (colorFile.empty() ? "colour texture" : "normal map") +
                  " does not follow its pattern"));
      }
      result.counts = {{"width", double(set->color->width)},
                       {"height", double(set->color->height)},
                       {"lobules", lobuleCount}};
      result.output = set;
      progress.progress(1.0);
    } catch (const std::exception& e) {
      result.error = sg::Diagnostic::inFile("texture", e.what());
    }
    return result;
  }
};

}  // namespace
}  // namespace hes::pipeline

HES_PLUGIN(HES_PLUGIN_STAGE, "texture", "texture", "generated liver texture and normal map",
           hes::pipeline::TextureStage)
