#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <vector>

namespace sg::haptics {

// One triangle of the haptic geometry in world coordinates, with the index of its material in
// the owning HapticScene.
struct HapticTriangle {
  glm::dvec3 a{0.0}, b{0.0}, c{0.0};
  std::uint32_t material = 0;
};

struct ClosestPoint {
  bool found = false;
  std::uint32_t triangle = 0;
  glm::dvec3 point{0.0};
  double distance = std::numeric_limits<double>::infinity();
};

struct SegmentHit {
  bool hit = false;
  std::uint32_t triangle = 0;
  double t = 1.0;  // along the segment, 0 at its start, 1 at its end
  glm::dvec3 point{0.0};
};

// Axis-aligned bounding-box tree over triangles, in one flat array (depth-first, the left child
// right after its parent), built by median split of the centroids along the widest axis. The
// queries use a fixed stack and never allocate, so the servo thread may call them.
class TriangleBvh {
 public:
  static constexpr int kLeafSize = 4;
  static constexpr int kMaxDepth = 60;

  TriangleBvh() = default;
  explicit TriangleBvh(const std::vector<HapticTriangle>& triangles);

  // The triangle point nearest `p` no farther than `radius`; found false if none is.
  ClosestPoint closestPoint(const glm::dvec3& p, double radius) const;
  // The first triangle the segment from -> to crosses (either side), leaving out the `ignoreCount`
  // triangles listed in `ignore` (the ones a proxy already rests on).
  SegmentHit firstHit(const glm::dvec3& from, const glm::dvec3& to,
                      const std::uint32_t* ignore = nullptr, int ignoreCount = 0) const;
  // Triangles the ray from `origin` along `direction` crosses: odd means inside a closed mesh.
  std::uint32_t countCrossings(const glm::dvec3& origin, const glm::dvec3& direction) const;

  // Scans every triangle: the reference the tree is tested and timed against.
  ClosestPoint closestPointBruteForce(const glm::dvec3& p, double radius) const;
  SegmentHit firstHitBruteForce(const glm::dvec3& from, const glm::dvec3& to) const;

  const std::vector<HapticTriangle>& triangles() const { return triangles_; }
  std::size_t nodeCount() const { return nodes_.size(); }
  int depth() const { return depth_; }

 private:
  struct Node {
    glm::dvec3 lo{0.0}, hi{0.0};
    std::uint32_t first = 0;  // leaf: first triangle; inner: index of the right child
    std::uint32_t count = 0;  // leaf: triangle count; inner: 0
  };
  std::uint32_t build(std::uint32_t begin, std::uint32_t end, int depth,
                      std::vector<glm::dvec3>& centroids);

  std::vector<HapticTriangle> triangles_;  // reordered so each leaf's are contiguous
  std::vector<Node> nodes_;
  int depth_ = 0;
};

// Nearest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::dvec3 closestPointOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                  const glm::dvec3& c);
// Segment parameter in [0, 1] where from + t (to - from) crosses triangle abc, or a negative
// value. Edges are widened by a relative tolerance so that a segment through a shared edge or
// vertex never slips between two triangles.
double segmentTriangle(const glm::dvec3& from, const glm::dvec3& to, const glm::dvec3& a,
                       const glm::dvec3& b, const glm::dvec3& c);

}  // namespace sg::haptics
