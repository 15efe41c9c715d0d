#pragma once

#include "sg/nodes/Geometry.h"

namespace hes::pipeline {

// Per-vertex tangents for a tangent-space normal map, from the triangles' texture coordinate
// gradients (Lengyel's method): xyz is the direction of increasing u, made orthogonal to the
// vertex normal, w (+1 or -1) whether increasing v runs along normal x tangent. Needs normals and
// texture unit 0; a vertex whose triangles give no usable gradient gets any unit vector
// orthogonal to its normal.
void computeTangents(sg::Geometry& geometry);

}  // namespace hes::pipeline
