#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "MarchingCubesTable.h"

namespace hes::pipeline {

// What flying edges needs to know of each marching cubes case, worked out once from
// MarchingCubesTable so that the cubes only look things up.
//
// Every element of the output has one owner that numbers it, so that the cubes can write the
// mesh in parallel without meeting: a vertex on a crossed grid edge belongs to the cube at the
// edge's lower end (cube edges 0, 4 and 8); an extra centroid vertex and the mesh edges inside a
// cube's polygons belong to that cube; a mesh edge on a cube face (a polygon side) belongs to the
// cube that has the face as its -x, -y or -z face. A face holds at most two segments; when it holds
// two, slot 0 is the one that touches the face's first grid edge (`kFaceFirstEdge`), which both
// cubes sharing the face see alike. The cube on the face's low side takes half-edge 2 e of mesh
// edge e, the cube on its high side 2 e + 1: OpenMesh's opposite half-edges.
class FlyingEdgesCases {
 public:
  static constexpr int kEdges = MarchingCubesTable::kEdges;
  static constexpr int kFaces = MarchingCubesTable::kFaces;
  // Corner references at or above this are the cube's centroid vertices.
  static constexpr std::uint8_t kCentroid = kEdges;
  // Side references: below kInternal, a face segment 2 f + slot; from kInternal on, half-edge
  // (ref - kInternal) & 1 of the cube's internal edge (ref - kInternal) >> 1.
  static constexpr std::uint8_t kInternal = 2 * kFaces;
  // Per face, the cube edge whose segment takes slot 0 when the face holds two.
  static constexpr std::array<std::uint8_t, kFaces> kFaceFirstEdge{4, 5, 0, 1, 0, 2};

  // One triangle of a case, outward facing for a right-handed grid: corner[i] and the half-edge
  // side[i] from corner i to corner i + 1.
  struct Triangle {
    std::array<std::uint8_t, 3> corner;
    std::array<std::uint8_t, 3> side;
  };
  // The triangles of one case with its ambiguous faces decided, and its centroid polygons.
  struct Recipe {
    std::uint32_t firstTriangle = 0, firstCentroid = 0;
    std::uint8_t triangles = 0, internalEdges = 0, centroids = 0;
  };
  // Per configuration: which cube edges the surface crosses and how many segments lie on each face.
  struct Crossings {
    std::uint16_t edges = 0;  // bit e: edge e
    std::array<std::uint8_t, kFaces> segments{};
  };

  static const FlyingEdgesCases& instance();

  const Crossings& crossings(int config) const { return crossings_[config]; }
  int ambiguousFaces(int config) const { return table_.ambiguousFaces(config); }
  const Recipe& recipe(int config, int joinedFaces) const {
    return recipes_[config * 64 + (joinedFaces & table_.ambiguousFaces(config))];
  }
  const Triangle* triangles(const Recipe& r) const { return triangles_.data() + r.firstTriangle; }
  // The cube edges of the recipe's centroid polygons, each as [count, edges...].
  const std::uint8_t* centroidPolygons(const Recipe& r) const {
    return centroidPolygons_.data() + r.firstCentroid;
  }

 private:
  FlyingEdgesCases();
  void build(int config, int joinedFaces);

  const MarchingCubesTable& table_;
  std::array<Crossings, 256> crossings_{};
  std::vector<Recipe> recipes_;
  std::vector<Triangle> triangles_;
  std::vector<std::uint8_t> centroidPolygons_;
};

}  // namespace hes::pipeline
