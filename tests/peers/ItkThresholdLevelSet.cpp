#include "ItkThresholdLevelSet.h"

#include <itkBinaryThresholdImageFilter.h>
#include <itkFastMarchingImageFilter.h>
#include <itkThresholdSegmentationLevelSetImageFilter.h>

#include <algorithm>
#include <chrono>
#include <limits>

#include "ItkVolume.h"

namespace hes_peers {

namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

ItkLevelSetResult runItkThresholdLevelSet(const hes::pipeline::ImageVolume& image,
                                          const std::vector<glm::ivec3>& seeds, double lower,
                                          double upper, const ItkLevelSetOptions& options) {
  using FastMarching = itk::FastMarchingImageFilter<ItkFloatImage, ItkFloatImage>;
  using LevelSet = itk::ThresholdSegmentationLevelSetImageFilter<ItkFloatImage, ItkFloatImage>;
  using Threshold = itk::BinaryThresholdImageFilter<ItkFloatImage, ItkLabelImage>;

  ItkLevelSetResult result;
  const ItkFloatImage::Pointer feature = toItk(image);
  try {
    auto nodes = FastMarching::NodeContainer::New();
    nodes->Initialize();
    for (std::size_t s = 0; s < seeds.size(); ++s) {
      FastMarching::NodeType node;
      ItkFloatImage::IndexType index;
      for (unsigned a = 0; a < 3; ++a)
        index[a] = seeds[s][int(a)];
      node.SetIndex(index);
      node.SetValue(-options.initialDistance);
      nodes->InsertElement(FastMarching::NodeContainer::ElementIdentifier(s), node);
    }
    // The level set filter wants its two inputs on one grid, so fast marching writes the
    // image's grid; its arrival times are then physical distances.
    auto fastMarching = FastMarching::New();
    fastMarching->SetTrialPoints(nodes);
    fastMarching->SetSpeedConstant(1.0);
    if (options.stoppingValue > 0.0) fastMarching->SetStoppingValue(options.stoppingValue);
    fastMarching->SetOutputRegion(feature->GetLargestPossibleRegion());
    fastMarching->SetOutputSpacing(feature->GetSpacing());
    fastMarching->SetOutputOrigin(feature->GetOrigin());
    fastMarching->SetOutputDirection(feature->GetDirection());

    auto levelSet = LevelSet::New();
    levelSet->SetPropagationScaling(options.propagationScaling);
    levelSet->SetCurvatureScaling(options.curvatureScaling);
    levelSet->SetMaximumRMSError(options.maxRmsError);
    levelSet->SetNumberOfIterations(itk::IdentifierType(options.maxIterations));
    levelSet->SetInput(fastMarching->GetOutput());
    levelSet->SetFeatureImage(feature);
    levelSet->SetIsoSurfaceValue(0.0);
    levelSet->SetLowerThreshold(lower);
    levelSet->SetUpperThreshold(upper);

    auto start = std::chrono::steady_clock::now();
    fastMarching->Update();
    result.fastMarchingMs = msSince(start);
    start = std::chrono::steady_clock::now();
    levelSet->Update();
    result.levelSetMs = msSince(start);
    result.iterations = int(levelSet->GetElapsedIterations());
    result.rmsChange = levelSet->GetRMSChange();

    auto threshold = Threshold::New();
    threshold->SetInput(levelSet->GetOutput());
    threshold->SetLowerThreshold(std::numeric_limits<float>::lowest());
    threshold->SetUpperThreshold(0.0f);
    threshold->SetInsideValue(1);
    threshold->SetOutsideValue(0);
    threshold->Update();

    result.mask = hes::pipeline::LabelVolume::create(image.geometry);
    const unsigned char* voxels = threshold->GetOutput()->GetBufferPointer();
    std::copy(voxels, voxels + image.voxels.size(), result.mask->voxels.begin());
  } catch (const itk::ExceptionObject& e) {
    result.error = e.GetDescription();
    result.mask = nullptr;
  }
  return result;
}

}  // namespace hes_peers
