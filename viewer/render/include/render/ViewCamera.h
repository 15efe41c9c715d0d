#pragma once

#include <glm/glm.hpp>

#include "sg/math/BoundingBox.h"

namespace hes::render {

// Where the scene is seen from: a view matrix and a symmetric perspective projection.
class ViewCamera {
 public:
  glm::dmat4 viewMatrix{1.0};
  double fovyDegrees = 30.0;  // osgviewer's default
  double zNear = 1.0;
  double zFar = 1000.0;
  glm::vec4 clearColor{0.2f, 0.2f, 0.4f, 1.0f};  // osgviewer's background

  glm::dmat4 projectionMatrix(double aspect) const;

  // osgviewer's home view: looking along +y at the centre of the bound's sphere, +z up, from
  // the distance at which the sphere just fits the narrower field of view; then fitClipPlanes.
  void home(const sg::BoundingBox& bound, double aspect);
  // Near and far planes that hold the bound's sphere, wherever the camera is.
  void fitClipPlanes(const sg::BoundingBox& bound);

  glm::dvec3 eye() const;
};

}  // namespace hes::render
