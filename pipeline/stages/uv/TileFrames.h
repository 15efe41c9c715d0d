#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "LowPolyTriangles.h"

namespace hes::pipeline {

// An isometry of tile space: x -> rotation * x + shift (rotation may be a reflection).
struct TileIsometry {
  glm::dmat2 rotation{1.0};
  glm::dvec2 shift{0.0};
  glm::dvec2 operator()(const glm::dvec2& x) const { return rotation * x + shift; }
  // This after `first`.
  TileIsometry after(const TileIsometry& first) const {
    return {rotation * first.rotation, rotation * first.shift + shift};
  }
};

// How the coarse triangles' tiles sit beside each other in tile space. Seen from triangle T's
// tile, the tile past its edge is its mirror image (TextureTile.h); the neighbour across that
// edge shows its own tile, laid down with its corners in some order. The isometry taking the
// neighbour's tile onto that mirror image is a symmetry of the pattern, so a point of the
// neighbour's tile and its image show the same texel, and the image continues T's coordinates
// without a seam. Walking around a coarse vertex composes these maps.
class TileFrames {
 public:
  explicit TileFrames(const LowPolyTriangles& lpm);

  // The isometry from triangle `from`'s tile space to `to`'s (extended) tile space: identity for
  // the same triangle, one edge map for neighbours, a walk around the shared vertex (the shorter
  // way) for triangles that share only a vertex; nullopt for triangles that share nothing.
  std::optional<TileIsometry> map(std::uint32_t from, std::uint32_t to) const;
  // The same for carrying the texels of several triangles (`occupied`, `to` among them; -1 for
  // none) into `from`'s tile at once, one fine triangle's corners: around a coarse vertex whose
  // triangles' tiles do not close up in 360 degrees, every walk goes round the same side (the
  // largest gap between the occupied triangles), so the corners agree with each other.
  std::optional<TileIsometry> map(std::uint32_t from, std::uint32_t to,
                                  const std::array<std::int32_t, 3>& occupied) const;

 private:
  TileIsometry edgeMap(std::uint32_t from, int edge) const;  // across `from`'s edge k (k, k+1)
  // The triangles around `vertex`, walking from `start` across the edge (k, k+1) each time;
  // empty where the walk meets a boundary.
  std::vector<std::uint32_t> fan(std::uint32_t start, std::uint32_t vertex) const;
  // The map from the tile of the triangle `steps` along `vertex`'s fan from `to` (direction 0:
  // as fan() walks, 1: the other way) into `to`'s tile.
  TileIsometry walk(std::uint32_t to, std::uint32_t vertex, int direction, std::size_t steps) const;

  const LowPolyTriangles& lpm_;
  std::vector<std::array<std::int32_t, 3>> neighbours_;  // across edge k; -1 on a boundary
};

}  // namespace hes::pipeline
