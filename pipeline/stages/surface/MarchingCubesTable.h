#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace hes::pipeline {

// The marching cubes case table, built once from first principles rather than typed in.
//
// A cube's corner c sits at (c & 1, (c >> 1) & 1, (c >> 2) & 1); its configuration has bit c set
// when corner c is inside (value above the iso value). On each face the inside corners are cut off
// by segments; a face with two diagonal inside corners is ambiguous and the caller decides per
// face whether its inside corners join across the face centre. Because that choice depends only
// on the face's own four values, both cubes sharing a face cut it identically, and the polygons
// traced along the segments glue into a closed 2-manifold. Every polygon is oriented so that its
// normal (right-hand rule) points from inside to outside.
class MarchingCubesTable {
 public:
  // Edge 0-3 run along x (at y = e & 1, z = e >> 1), 4-7 along y (x = e & 1, z = (e >> 1) & 1),
  // 8-11 along z (x = e & 1, y = (e >> 1) & 1).
  static constexpr int kEdges = 12;
  // Faces: 0 x = 0, 1 x = 1, 2 y = 0, 3 y = 1, 4 z = 0, 5 z = 1.
  static constexpr int kFaces = 6;
  // Corners of each face, counter-clockwise seen from outside the cube.
  static constexpr std::array<std::array<int, 4>, kFaces> kFaceCorners{{
      {0, 4, 6, 2},
      {1, 3, 7, 5},
      {0, 1, 5, 4},
      {2, 6, 7, 3},
      {0, 2, 3, 1},
      {4, 5, 7, 6},
  }};

  static int edgeBetween(int cornerA, int cornerB);
  // The two corners of an edge, lower one first.
  static std::array<int, 2> edgeCorners(int edge);
  // Bit f set when the edge lies on face f.
  static int edgeFaces(int edge);

  // How a polygon becomes triangles: a fan from its first vertex, or (when every fan would put a
  // diagonal on a cube face, where the neighbouring cube could draw the same edge) a fan around
  // an extra vertex at the polygon's centroid.
  enum class Fill : std::uint8_t { Fan = 0, Centroid = 1 };

  // The polygons of one case, packed as [vertex count, Fill, edge ids...] per polygon.
  std::span<const std::uint8_t> polygons(int config, int joinedFaces) const {
    const Entry& e = entries_[config * 64 + (joinedFaces & ambiguousFaces_[config])];
    return {data_.data() + e.begin, e.size};
  }
  // Bit f set when face f of this configuration has two diagonal inside corners.
  int ambiguousFaces(int config) const { return ambiguousFaces_[config]; }

  static const MarchingCubesTable& instance();

 private:
  MarchingCubesTable();
  void build(int config, int joinedFaces);

  struct Entry {
    std::uint32_t begin = 0;
    std::uint8_t size = 0;
  };
  std::array<std::uint8_t, 256> ambiguousFaces_{};
  std::array<Entry, 256 * 64> entries_{};
  std::vector<std::uint8_t> data_;
};

}  // namespace hes::pipeline
