#pragma once

#include <glm/glm.hpp>
#include <string>
#include <variant>
#include <vector>

#include "pipeline/stage/Stage.h"

namespace hes::pipeline {

// Where a segmentation's series, seeds and window come from, as `segment` and `liver` take them
// on the command line (and a viewer from its own --dicom/--volume and clicks): a case folder, or
// a DICOM folder or a MetaImage file with seeds and the window.
struct SegmentationRequest {
  std::string dicom, volume, caseDir, series;
  std::vector<std::string> seeds, seedsMm;  // "i,j,k" / "x,y,z", one seed each
  double lower = 0, upper = 0;
  bool haveLower = false, haveUpper = false;  // --case supplies what is not given
  std::string truth;                          // a reference mask, or empty
};

// The first two steps of a segmentation: the case folder applied, the seeds and the window
// checked (errors name `command`).
struct SegmentationSource {
  std::string sourceStage;  // "dicom" or "volume"
  ParameterValues sourceValues;
  ParameterValues levelsetValues;   // seeds (or seeds_mm), lower, upper
  std::string source;               // the folder or file, for the input hash
  std::string truth;                // a reference mask, when the case or the user names one
  std::string preset;               // the case's liver preset, when its case.json names one
  std::vector<glm::ivec3> seeds;    // voxel seeds, or
  std::vector<glm::dvec3> seedsMm;  // seeds in patient mm (each to its nearest voxel)
  double lower = 0, upper = 0;
};

// The error is a sentence for the user, naming the option at fault ("--lower (5) must be below
// --upper (3)", "DIR: no such folder").
std::variant<SegmentationSource, std::string> resolveSegmentation(SegmentationRequest request,
                                                                  const char* command);

// The shortest text that reads back as the same double (593.2, not 593.20000000000005): how
// thresholds travel to the level set stage, so a case file's numbers give the same run.
std::string shortestText(double value);

}  // namespace hes::pipeline
