#pragma once

// ITK's threshold level set as its ThresholdSegmentationLevelSetImageFilter example runs it:
// fast marching from the seeds gives the initial level set (zero at `initialDistance` from the
// seeds), the filter evolves it on the unsmoothed image, and phi <= 0 is the mask.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "pipeline/volume/Volume.h"
#include "sg/core/ref_ptr.h"

namespace hes_peers {

// The example's values (ITK's Examples/Segmentation/ThresholdSegmentationLevelSetImageFilter).
struct ItkLevelSetOptions {
  double initialDistance = 5.0;  // in the image's physical units (mm)
  double curvatureScaling = 1.0;
  double propagationScaling = 1.0;
  double maxRmsError = 0.02;
  int maxIterations = 1200;
  // Fast marching stops at this distance (mm); 0 marches over the whole image, as the example.
  double stoppingValue = 0.0;
};

struct ItkLevelSetResult {
  sg::ref_ptr<hes::pipeline::LabelVolume> mask;  // null on error
  std::string error;                             // ITK's exception text
  double fastMarchingMs = 0.0;
  double levelSetMs = 0.0;
  int iterations = 0;
  double rmsChange = 0.0;
};

ItkLevelSetResult runItkThresholdLevelSet(const hes::pipeline::ImageVolume& image,
                                          const std::vector<glm::ivec3>& seeds, double lower,
                                          double upper, const ItkLevelSetOptions& options);

}  // namespace hes_peers
