#pragma once

#include <array>
#include <cmath>
#include <glm/glm.hpp>

namespace hes::pipeline {

// The contract between the uv stage and the texture stage. Every coarse (LPM) triangle shows one
// equilateral tile. The texture's pattern has the full symmetry of the tiling by equilateral
// triangles (p6m): each tile is symmetric under its own rotations and reflections and mirrors
// its neighbours across every edge. So whichever of its corners a coarse triangle gives to which
// tile corner, the texture matches across every coarse edge, and coordinates past a tile's edge
// (a straddling fine triangle's negative barycentrics) show the neighbouring tile, as they should.
//
// Tile space has tiles of side 1; the pattern repeats with the rectangle 1 x sqrt(3) there, which
// texture coordinates [0, 1)^2 cover (wrap: repeat). So the image is sqrt(3) times taller than
// wide, which keeps texels square on the surface.
struct TextureTile {
  static constexpr double kSqrt3 = 1.7320508075688772;
  // The tile's corners in texture coordinates (u right, v up; v = 0 is the image's bottom row).
  static constexpr std::array<glm::dvec2, 3> kCornersUv{glm::dvec2(0.0, 0.0), glm::dvec2(1.0, 0.0),
                                                        glm::dvec2(0.5, 0.5)};
  // Height of a texture image of this width.
  static int heightFor(int width) { return int(std::lround(width * kSqrt3)); }
  // Texture coordinates to tile space (where the tile is equilateral with side 1) and back.
  static glm::dvec2 toTileSpace(const glm::dvec2& uv) { return {uv.x, uv.y * kSqrt3}; }
  static glm::dvec2 toUv(const glm::dvec2& tile) { return {tile.x, tile.y / kSqrt3}; }
};

}  // namespace hes::pipeline
