#pragma once

#include <glm/glm.hpp>

#include "sg/nodes/Group.h"

namespace sg {

// A group whose children are placed by a matrix (column vectors, as GLM and OpenGL use):
// world = matrix * local. Double precision, as osg::MatrixTransform.
class Transform : public Inherit<Group, Transform> {
 public:
  glm::dmat4 matrix{1.0};
};

}  // namespace sg
