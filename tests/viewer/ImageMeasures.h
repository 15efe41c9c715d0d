#pragma once

#include <glm/glm.hpp>

#include "sg/state/Image.h"

namespace hes_test {

// Properties of a rendered RGB8 image against its background colour: what tests compare
// instead of pixels.
struct ImageMeasures {
  double coverage = 0.0;         // fraction of pixels that are not background
  glm::dvec2 centroid{0.0};      // mean position of those pixels (x right, y down)
  double luminanceStdDev = 0.0;  // spread of their luminance
  glm::dvec3 meanColor{0.0};     // their mean colour, 0..255

  static ImageMeasures of(const sg::Image& image, glm::ivec3 background, int tolerance = 8);
};

// Fraction of pixels whose channels differ by more than `tolerance` between two images.
double differentFraction(const sg::Image& a, const sg::Image& b, int tolerance = 8);

}  // namespace hes_test
