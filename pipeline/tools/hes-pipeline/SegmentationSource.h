#pragma once

#include <filesystem>
#include <string>
#include <variant>

#include "PipelineCommands.h"
#include "pipeline/stage/Stage.h"
#include "pipeline/volume/Volume.h"
#include "sg/io/Registry.h"

namespace hes::pipeline {

// The first two steps of a segmentation, from segment-style arguments: the case folder applied,
// the seeds and the window checked (errors name `command`).
struct SegmentationSource {
  std::string sourceStage;  // "dicom" or "volume"
  ParameterValues sourceValues;
  ParameterValues levelsetValues;
  std::string source;  // the folder or file, for the input hash
  std::string truth;   // a reference mask, when the case or the user names one
};

// A reference mask: a MetaImage, or a DICOM series of a mask (every non-zero voxel inside).
std::variant<sg::ref_ptr<LabelVolume>, sg::Diagnostic> readReferenceMask(
    const std::filesystem::path& path, sg::Registry& registry);

std::variant<SegmentationSource, std::string> resolveSegmentation(SegmentArguments arguments,
                                                                  const char* command);

}  // namespace hes::pipeline
