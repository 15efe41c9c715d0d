#pragma once

#include <glm/glm.hpp>

#include "render/StereoSettings.h"
#include "render/ViewCamera.h"
#include "sg/math/BoundingBox.h"

namespace hes::render {

enum class Eye { Left, Right };

struct EyeMatrices {
  glm::dmat4 view{1.0};        // world -> this eye
  glm::dmat4 projection{1.0};  // this eye -> clip
};

// The view and projection of each eye, as OpenSceneGraph computes them for a monitor or a
// power wall (osg::DisplaySettings::computeLeftEyeView/ProjectionImplementation, with the
// fusion distance osgViewer takes from its manipulator): each eye moves sideways by half of
// eyeSeparation * fusionDistance / screenDistance, and its projection is sheared by
// eyeSeparation / (2 screenDistance) back toward the centre, so that both frusta meet on the
// plane at the fusion distance. A point on that plane projects to the same pixel in both eyes;
// a nearer one lies further right in the left eye than in the right (crossed parallax, in front
// of the screen), a farther one the other way round.
class StereoCameras {
 public:
  StereoCameras(const StereoSettings& settings, const ViewCamera& camera, double fusionDistance);

  // The matrices of `eye` for a viewport of that aspect.
  // swapEyes gives each eye the other's.
  EyeMatrices eye(Eye eye, double aspect) const;

  double fusionDistance() const { return fusionDistance_; }

  // osgViewer's fusion distance: from the eye to the centre the manipulator turns about, here
  // the centre of the scene's bound; the screen distance when there is no bound.
  static double fusionDistanceTo(const ViewCamera& camera, const sg::BoundingBox& bound,
                                 double screenDistance);

 private:
  StereoSettings settings_;
  ViewCamera camera_;
  double fusionDistance_;
};

}  // namespace hes::render
