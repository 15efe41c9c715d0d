#include "render/StereoCameras.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace hes::render {

StereoCameras::StereoCameras(const StereoSettings& settings, const ViewCamera& camera,
                             double fusionDistance)
    : settings_(settings), camera_(camera), fusionDistance_(fusionDistance) {}

EyeMatrices StereoCameras::eye(Eye which, double aspect) const {
  const glm::dmat4 projection = camera_.projectionMatrix(aspect);
  if (settings_.mode == StereoMode::Mono || !(settings_.screenDistance > 0.0))
    return {camera_.viewMatrix, projection};
  // +1 for the left eye: its camera moves to -x, so the scene moves to +x in its eye space.
  double side = which == Eye::Left ? 1.0 : -1.0;
  if (settings_.swapEyes) side = -side;
  const double iod = settings_.eyeSeparation;
  const double sd = settings_.screenDistance;
  const double offset = side * 0.5 * iod * (fusionDistance_ / sd);
  // The shear x' = x + k z (z < 0 in front) undoes the offset at z = -fusionDistance.
  glm::dmat4 shear(1.0);
  shear[2][0] = side * iod / (2.0 * sd);
  EyeMatrices out;
  out.view = glm::translate(glm::dmat4(1.0), glm::dvec3(offset, 0.0, 0.0)) * camera_.viewMatrix;
  out.projection = projection * shear;
  return out;
}

double StereoCameras::fusionDistanceTo(const ViewCamera& camera, const sg::BoundingBox& bound,
                                       double screenDistance) {
  if (!bound.valid()) return screenDistance;
  const double d = glm::length(bound.center() - camera.eye());
  return std::isfinite(d) && d > 0.0 ? d : screenDistance;
}

}  // namespace hes::render
