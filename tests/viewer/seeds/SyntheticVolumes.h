#pragma once

#include <glm/glm.hpp>

#include "pipeline/volume/Volume.h"
#include "sg/core/ref_ptr.h"

namespace hes_test {

// A small volume for the seed-picking tests: background 10, an ellipsoid of 200 (with a
// whole-number ramp of 0..20 across i so slices are not flat) and a ball of 400 inside it.
sg::ref_ptr<hes::pipeline::ImageVolume> seedTestVolume(glm::ivec3 dims,
                                                       glm::dvec3 spacing = glm::dvec3(1.0),
                                                       glm::dmat3 direction = glm::dmat3(1.0));

}  // namespace hes_test
