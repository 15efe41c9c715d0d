// The dicom stage: a folder of DICOM files to one ImageVolume (readDicomSeries does the work).
#include "DicomSeriesReader.h"
#include "pipeline/stage/Stage.h"
#include "sg/io/Plugin.h"

namespace hes::pipeline {
namespace {

class DicomStage : public Stage {
 public:
  std::string name() const override { return "dicom"; }
  std::string description() const override {
    return "reads one DICOM series of a folder (recursively) into an image volume";
  }
  std::vector<DataType> inputs() const override { return {}; }
  DataType output() const override { return DataType::ImageVolume; }
  std::vector<ParameterSpec> parameters() const override {
    return {{"folder", ParameterType::String, "", "the folder holding the series", true},
            {"series", ParameterType::String, "",
             "SeriesInstanceUID to read when the folder holds several"}};
  }
  StageResult run(const StageInputs&, const ParameterValues& values,
                  ProgressSink& progress) override {
    StageResult result;
    try {
      const std::string folder = values.at("folder");
      if (folder.empty()) {
        result.error = sg::Diagnostic::inFile("dicom", "the parameter 'folder' is empty");
        return result;
      }
      progress.progress(0.0);
      DicomReadOptions options;
      options.seriesUid = values.at("series");
      DicomReadResult read = readDicomSeries(folder, options);
      result.warnings = read.warnings;
      if (!read.ok()) {
        result.error = read.error.value_or(sg::Diagnostic::inFile(folder, "no volume read"));
        return result;
      }
      const auto dims = read.volume->geometry.dims;
      result.counts = {{"columns", dims.x},
                       {"rows", dims.y},
                       {"slices", dims.z},
                       {"voxels", double(read.volume->geometry.voxelCount())},
                       {"warnings", double(read.warnings.size())}};
      result.output = read.volume;
      progress.progress(1.0);
    } catch (const std::exception& e) {
      result.error = sg::Diagnostic::inFile("dicom", e.what());
    }
    return result;
  }
};

}  // namespace
}  // namespace hes::pipeline

HES_PLUGIN(HES_PLUGIN_STAGE, "dicom", "dicom", "DICOM series to an image volume (DCMTK)",
           hes::pipeline::DicomStage)
