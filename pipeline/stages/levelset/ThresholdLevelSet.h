#pragma once

#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <variant>
#include <vector>

#include "pipeline/volume/Volume.h"
#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

enum class WindowRefinement { Auto, On, Off };

// Parameters of segmentThresholdLevelSet. Lengths are in millimetres so that one set of
// defaults serves 0.74 mm CT voxels and 7.7 mm MRI slices alike.
struct LevelSetParameters {
  double lower = 0.0;
  double upper = 0.0;
  std::vector<glm::ivec3> seeds;  // voxel indices (i, j, k)

  // Gaussian pre-smoothing of the image (mm); axes whose spacing exceeds 3 sigma are left alone.
  double smoothingSigmaMm = 1.0;
  // The speed ramps linearly from -1 to 1 over this fraction of the window at each threshold.
  double rampFraction = 0.1;
  // Initial front: the region grown from the seeds inside the window, opened by this radius so
  // that bridges thinner than twice the radius to neighbouring organs are cut.
  double openingRadiusMm = 10.0;
  // Radius of the spheres around the seeds that are always part of the initial front.
  double initialRadiusMm = 3.0;
  // Splitting the opening's eroded core at thin necks (0: off): where two parts of the core meet
  // at a depth below neckRatio times the shallower part's deepest point, they stay apart, so a
  // neighbour as thick as the organ that touches it across a broad but shallow contact (the heart
  // on the left lobe's tip across a 7.7 mm slice) leaves the front, and the organ's statistics.
  // 0.73 is the middle of the ratios that cut the heart off chaos-mr-t2spir-1 (0.70 to 0.77);
  // the phantom is unchanged up to 0.78 and the CT case gains from 0.72 on.
  double neckRatio = 0.73;
  // Refining the lower threshold from the organ's own statistics: median - lowerSpreads x the
  // robust spread of the smoothed image over the opened initial front's core, where that is above
  // `lower`. Auto: for MR (uncalibrated signal), not for CT (Hounsfield units).
  WindowRefinement refineWindow = WindowRefinement::Auto;
  double lowerSpreads = 2.75;
  double propagationWeight = 1.0;
  double curvatureWeight = 2.0;  // mm: fronts with mean curvature above 1/weight stop growing
  int maxIterations = 20;
  double maxRmsChange = 0.002;  // mm per iteration, over the narrow band
  int reinitInterval = 20;      // iterations between signed-distance re-initialisations
  bool fillHoles = true;        // 3D holes, then holes in each axial slice
  int threads = 2;
  // Called with the fraction done (0..1) after each phase and iteration; may be empty.
  std::function<void(double)> progress;
  // Asked between phases and after every iteration; true stops the segmentation with an error
  // (a viewer's Cancel). May be empty.
  std::function<bool()> cancelled;
};

// What the segmentation did, for a stage's counts and log.
struct LevelSetReport {
  int iterations = 0;
  double lastRmsChange = 0.0;
  std::size_t initialVoxels = 0;  // in the initial front
  std::size_t finalVoxels = 0;
  // The core's statistics and the refined lower threshold, when the window was refined.
  double organMedian = 0.0, organSpread = 0.0, refinedLower = 0.0;
  double smoothingMs = 0, initialFrontMs = 0, evolutionMs = 0, finishMs = 0;
  std::vector<std::string> warnings;  // e.g. a seed whose intensity lies outside the window
};

// Threshold level set in the manner of ITK's ThresholdSegmentationLevelSetImageFilter: speed
// positive inside [lower, upper] and negative outside, a mean-curvature term, narrow-band update
// on a signed distance in mm; then the inside component that holds the seeds, holes filled.
// Errors: no seeds, a seed outside the volume, lower >= upper, every seed outside the window.
// A seed outside the window alone is a warning in `report`.
std::variant<sg::ref_ptr<LabelVolume>, sg::Diagnostic> segmentThresholdLevelSet(
    const ImageVolume& image, const LevelSetParameters& parameters,
    LevelSetReport* report = nullptr);

}  // namespace hes::pipeline
