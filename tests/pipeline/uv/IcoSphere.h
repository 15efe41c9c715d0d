#pragma once

#include <cstdint>
#include <glm/glm.hpp>

#include "pipeline/mesh/SurfaceMesh.h"

namespace hes_test {

// A closed, outward icosphere of 20 * 4^subdivisions triangles around `centre`, its vertices at
// `radius` times (1 + noise * a uniform random number in [-1, 1]), turned by `rotation` (so that
// a coarse and a fine sphere's vertices do not line up).
hes::pipeline::TriMesh icoSphere(int subdivisions, double radius, double noise = 0.0,
                                 std::uint32_t seed = 1,
                                 const glm::dmat3& rotation = glm::dmat3(1.0),
                                 const glm::dvec3& centre = glm::dvec3(0.0));

// A rotation by `angle` radians about `axis`.
glm::dmat3 rotation(const glm::dvec3& axis, double angle);

}  // namespace hes_test
