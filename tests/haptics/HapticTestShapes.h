#pragma once

#include <memory>

#include "sg/core/ref_ptr.h"
#include "sg/haptics/HapticScene.h"
#include "sg/nodes/Geometry.h"

namespace hes_test {

// A closed icosphere (20 * 4^subdivisions triangles, wound outward), in scene units.
sg::ref_ptr<sg::Geometry> icosphere(double radius, int subdivisions,
                                    const glm::dvec3& centre = glm::dvec3(0.0));
// A square of half-size `half` in the z = 0 plane (two triangles): a flat wall facing +z.
sg::ref_ptr<sg::Geometry> floorSquare(double half);

// A scene of one HapticNode (with `material`) over `geometry`, as a HapticScene.
sg::haptics::HapticScene hapticScene(const sg::ref_ptr<sg::Geometry>& geometry,
                                     const sg::TissueMaterial& material = {});

}  // namespace hes_test
