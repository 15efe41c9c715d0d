#pragma once

#include <string>
#include <variant>

#include "PipelineCommands.h"
#include "pipeline/stage/Stage.h"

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

std::variant<SegmentationSource, std::string> resolveSegmentation(SegmentArguments arguments,
                                                                  const char* command);

}  // namespace hes::pipeline
