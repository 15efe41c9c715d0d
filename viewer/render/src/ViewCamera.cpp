#include "render/ViewCamera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace hes::render {

glm::dmat4 ViewCamera::projectionMatrix(double aspect) const {
  return glm::perspective(glm::radians(fovyDegrees), aspect > 0.0 ? aspect : 1.0, zNear, zFar);
}

void ViewCamera::home(const sg::BoundingBox& bound, double aspect) {
  const glm::dvec3 center = bound.valid() ? bound.center() : glm::dvec3(0.0);
  const double radius = bound.valid() && bound.radius() > 0.0 ? bound.radius() : 1.0;
  const double halfV = glm::radians(fovyDegrees) * 0.5;
  const double halfH = std::atan(std::tan(halfV) * (aspect > 0.0 ? aspect : 1.0));
  const double distance = radius / std::sin(std::min(halfV, halfH));
  viewMatrix =
      glm::lookAt(center + glm::dvec3(0.0, -distance, 0.0), center, glm::dvec3(0.0, 0.0, 1.0));
  fitClipPlanes(bound);
}

void ViewCamera::fitClipPlanes(const sg::BoundingBox& bound) {
  if (!bound.valid()) return;
  const double radius = std::max(bound.radius(), 1e-6);
  const double distance = glm::length(bound.center() - eye());
  zFar = distance + radius * 1.05;
  zNear = std::max(distance - radius * 1.05, zFar * 1e-4);
}

glm::dvec3 ViewCamera::eye() const {
  return glm::dvec3(glm::inverse(viewMatrix)[3]);
}

}  // namespace hes::render
