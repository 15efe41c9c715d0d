#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace sg {

class Geometry;

// osgUtil::SmoothingVisitor's path for a crease angle other than pi ("smooth_new" in
// OpenSceneGraph 3.6.5), reproduced step for step because its result depends on the order of
// every step:
//  1. unit face normals summed per vertex index (no welding by position), then normalised;
//  2. a corner whose face normal is further than cos(angle / 2) from its vertex normal marks the
//     vertex as a problem (in the order the corners are met);
//  3. each problem vertex with more than one triangle is split: with two triangles the second
//     gets a copy; with more, triangles are grouped greedily around the first remaining one
//     (face normals within cos(angle / 2) of it) and every group, the first included, gets a
//     copy appended to all per-vertex arrays; the original then serves only non-triangle sets;
//  4. every primitive set that yielded a triangle becomes an indexed triangle list;
//  5. step 1 again over the new triangles.
// Triangles repeating an index are left out (and so dropped from rebuilt sets), as OSG does.
class CreaseSplitter {
 public:
  CreaseSplitter(Geometry& geometry, double creaseAngle);
  void run();

 private:
  struct Triangle {
    std::uint32_t set;
    std::array<std::uint32_t, 3> corners;
  };

  void collectTriangles();
  void accumulateNormals();
  void findProblemVertices();
  void splitProblemVertices();
  void splitVertex(std::uint32_t vertex, std::vector<std::uint32_t>& triangles);
  void moveCorner(std::uint32_t triangle, std::uint32_t from, std::uint32_t to);
  std::uint32_t duplicateVertex(std::uint32_t vertex);
  void rebuildPrimitiveSets();

  Geometry& geometry_;
  float maxDeviationDot_;
  std::vector<Triangle> triangles_;
  std::vector<glm::vec3> faceNormals_;  // unit, one per triangle; positions never move
  std::vector<std::uint32_t> problemVertices_;
  std::vector<std::uint32_t> problemOffsets_;  // triangles of problem i: [offsets[i], offsets[i+1])
  std::vector<std::uint32_t> problemTriangles_;
};

}  // namespace sg
