// The volume stage: a MetaImage file to one ImageVolume (readImageVolume does the work).
#include "pipeline/io/MetaImage.h"
#include "pipeline/stage/Stage.h"
#include "sg/io/Plugin.h"

namespace hes::pipeline {
namespace {

class VolumeStage : public Stage {
 public:
  std::string name() const override { return "volume"; }
  std::string description() const override {
    return "reads a MetaImage (.mha, or .mhd with its data file) into an image volume";
  }
  std::vector<DataType> inputs() const override { return {}; }
  DataType output() const override { return DataType::ImageVolume; }
  std::vector<ParameterSpec> parameters() const override {
    return {{"file", ParameterType::String, "", "the .mha or .mhd file", true}};
  }
  StageResult run(const StageInputs&, const ParameterValues& values,
                  ProgressSink& progress) override {
    StageResult result;
    try {
      const std::string file = values.at("file");
      if (file.empty()) {
        result.error = sg::Diagnostic::inFile("volume", "the parameter 'file' is empty");
        return result;
      }
      progress.progress(0.0);
      auto read = readImageVolume(file);
      if (auto* error = std::get_if<sg::Diagnostic>(&read)) {
        result.error = *error;
        return result;
      }
      auto volume = std::get<sg::ref_ptr<ImageVolume>>(read);
      const auto dims = volume->geometry.dims;
      result.counts = {{"columns", dims.x},
                       {"rows", dims.y},
                       {"slices", dims.z},
                       {"voxels", double(volume->geometry.voxelCount())}};
      result.output = volume;
      progress.progress(1.0);
    } catch (const std::exception& e) {
      result.error = sg::Diagnostic::inFile("volume", e.what());
    }
    return result;
  }
};

}  // namespace
}  // namespace hes::pipeline

HES_PLUGIN(HES_PLUGIN_STAGE, "volume", "volume", "MetaImage file to an image volume",
           hes::pipeline::VolumeStage)
