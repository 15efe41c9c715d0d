#pragma once

#include <array>
#include <glm/glm.hpp>

namespace hes::pipeline::texture {

// The symmetry group p6m of the tiling of the plane by equilateral triangles of side 1 in tile
// space (pipeline/texture/TextureTile.h): the 12 symmetries of the hexagon around a tile corner
// and the lattice translations (1, 0), (1/2, sqrt(3)/2). Its fundamental domain is the 30-60-90
// triangle between the tile corner (0, 0), the edge midpoint (1/2, 0) and the tile centroid
// (1/2, sqrt(3)/6). A pattern evaluated only on fold(p) has the tiling's full symmetry, so every
// tile mirrors its neighbours and the texture repeats exactly.
struct TileSymmetry {
  static constexpr double kSqrt3 = 1.7320508075688772;
  static constexpr glm::dvec2 kLatticeA{1.0, 0.0};
  static constexpr glm::dvec2 kLatticeB{0.5, kSqrt3 / 2.0};
  static constexpr glm::dvec2 kCorner{0.0, 0.0};
  static constexpr glm::dvec2 kMidpoint{0.5, 0.0};
  static constexpr glm::dvec2 kCentroid{0.5, kSqrt3 / 6.0};

  // The point of the fundamental domain that p is equivalent to.
  static glm::dvec2 fold(glm::dvec2 p);
  // The 12 linear parts about a tile corner: 6 rotations by k * 60 degrees, then 6 reflections
  // across the lines at k * 30 degrees.
  static const std::array<glm::dmat2, 12>& pointGroup();
  // Whether p lies in the fundamental domain (closed, up to eps).
  static bool inDomain(glm::dvec2 p, double eps = 1e-12);
};

}  // namespace hes::pipeline::texture
