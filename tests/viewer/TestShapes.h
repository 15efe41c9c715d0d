#pragma once

#include <glm/glm.hpp>

#include "sg/core/ref_ptr.h"
#include "sg/nodes/Geometry.h"
#include "sg/state/Image.h"

namespace hes_test {

// A UV sphere around the origin with outward normals and (u, v) texture coordinates.
sg::ref_ptr<sg::Geometry> makeSphere(double radius, int slices = 48, int stacks = 24);
// A square in the x-z plane (facing -y, the home view's direction) from -half to +half, with
// texture coordinates 0..1 and normals toward -y.
sg::ref_ptr<sg::Geometry> makeSquare(double half);
// A checkerboard of `cells` x `cells` squares, black and white, RGB8.
sg::ref_ptr<sg::Image> makeChecker(int size, int cells);

}  // namespace hes_test
