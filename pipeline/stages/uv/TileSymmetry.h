#pragma once

#include <glm/glm.hpp>

namespace hes::pipeline {

// The symmetry group of the texture tiling (p6m, TextureTile.h) acting on tile space: mirrors
// along every tile edge and every tile median, 6-fold centres at the tile corners. Two points
// show the same texel exactly when their folds into the fundamental domain agree.
class TileSymmetry {
 public:
  // The image of `tile` in the fundamental domain, the 30-60-90 triangle with corners (0, 0),
  // (1/2, 0) and (1/2, sqrt(3)/6) (a tile corner, an edge midpoint, the tile centre).
  static glm::dvec2 fold(const glm::dvec2& tile);
  // Largest distance between the folds of points along the segments a0-a1 and b0-b1 (at both
  // ends and at `samples` points between): zero when one symmetry maps the first segment onto the
  // second, i.e. the texture along an edge seen from its two faces continues.
  static double segmentMismatch(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& b0,
                                const glm::dvec2& b1, int samples = 7);
};

}  // namespace hes::pipeline
