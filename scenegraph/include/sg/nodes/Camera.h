#pragma once

#include <glm/glm.hpp>

#include "sg/nodes/Group.h"

namespace sg {

// A group seen through a view and projection; the renderer sets the viewport.
class Camera : public Inherit<Group, Camera> {
 public:
  glm::dmat4 viewMatrix{1.0};
  glm::dmat4 projectionMatrix{1.0};
  glm::ivec4 viewport{0, 0, 0, 0};
  glm::vec4 clearColor{0.2f, 0.2f, 0.4f, 1.0f};
};

}  // namespace sg
