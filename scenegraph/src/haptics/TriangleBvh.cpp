#include "sg/haptics/TriangleBvh.h"

#include <algorithm>
#include <numeric>

namespace sg::haptics {

namespace {

constexpr double kEdgeTolerance = 1e-9;

// Möller–Trumbore; t in [0, tMax] where origin + t dir crosses abc, else negative.
double rayTriangle(const glm::dvec3& origin, const glm::dvec3& dir, const glm::dvec3& a,
                   const glm::dvec3& b, const glm::dvec3& c, double tMax) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 p = glm::cross(dir, e2);
  const double det = glm::dot(e1, p);
  const double scale = glm::dot(e1, e1) * glm::dot(dir, dir);
  if (det * det <= 1e-24 * scale * glm::dot(e2, e2)) return -1.0;  // parallel
  const double inv = 1.0 / det;
  const glm::dvec3 s = origin - a;
  const double u = glm::dot(s, p) * inv;
  if (u < -kEdgeTolerance || u > 1.0 + kEdgeTolerance) return -1.0;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(dir, q) * inv;
  if (v < -kEdgeTolerance || u + v > 1.0 + kEdgeTolerance) return -1.0;
  const double t = glm::dot(e2, q) * inv;
  if (t < 0.0 || t > tMax) return -1.0;
  return t;
}

double boxDistance2(const glm::dvec3& p, const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 d = glm::max(glm::max(lo - p, p - hi), glm::dvec3(0.0));
  return glm::dot(d, d);
}

// Slab test: whether origin + t dir meets the box for some t in [0, tMax]; tNear its entry.
bool rayBox(const glm::dvec3& origin, const glm::dvec3& invDir, const glm::dvec3& lo,
            const glm::dvec3& hi, double tMax, double& tNear) {
  const glm::dvec3 t0 = (lo - origin) * invDir, t1 = (hi - origin) * invDir;
  const glm::dvec3 tmin = glm::min(t0, t1), tmax = glm::max(t0, t1);
  tNear = std::max(std::max(tmin.x, tmin.y), std::max(tmin.z, 0.0));
  const double tFar = std::min(std::min(tmax.x, tmax.y), std::min(tmax.z, tMax));
  return tNear <= tFar * (1.0 + 1e-12) + 1e-300;
}

glm::dvec3 inverse(const glm::dvec3& d) {
  auto inv = [](double x) {
    // A finite stand-in for 1/0, so that 0 * it stays 0 in the slab test (inf would give NaN).
    return 1.0 / (x == 0.0 ? 1e-300 : x);
  };
  return {inv(d.x), inv(d.y), inv(d.z)};
}

}  // namespace

glm::dvec3 closestPointOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                  const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return a;  // degenerate triangle
  const double denom = 1.0 / sum;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double segmentTriangle(const glm::dvec3& from, const glm::dvec3& to, const glm::dvec3& a,
                       const glm::dvec3& b, const glm::dvec3& c) {
  return rayTriangle(from, to - from, a, b, c, 1.0);
}

TriangleBvh::TriangleBvh(const std::vector<HapticTriangle>& triangles) : triangles_(triangles) {
  if (triangles_.empty()) return;
  std::vector<glm::dvec3> centroids(triangles_.size());
  for (std::size_t i = 0; i < triangles_.size(); ++i)
    centroids[i] = (triangles_[i].a + triangles_[i].b + triangles_[i].c) / 3.0;
  nodes_.reserve(2 * triangles_.size() / kLeafSize + 2);
  build(0, std::uint32_t(triangles_.size()), 1, centroids);
}

std::uint32_t TriangleBvh::build(std::uint32_t begin, std::uint32_t end, int depth,
                                 std::vector<glm::dvec3>& centroids) {
  const std::uint32_t index = std::uint32_t(nodes_.size());
  nodes_.push_back({});
  depth_ = std::max(depth_, depth);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  glm::dvec3 clo = lo, chi = hi;
  for (std::uint32_t i = begin; i < end; ++i) {
    const HapticTriangle& t = triangles_[i];
    lo = glm::min(lo, glm::min(t.a, glm::min(t.b, t.c)));
    hi = glm::max(hi, glm::max(t.a, glm::max(t.b, t.c)));
    clo = glm::min(clo, centroids[i]);
    chi = glm::max(chi, centroids[i]);
  }
  nodes_[index].lo = lo;
  nodes_[index].hi = hi;
  const glm::dvec3 extent = chi - clo;
  if (end - begin <= std::uint32_t(kLeafSize) || depth >= kMaxDepth ||
      std::max(extent.x, std::max(extent.y, extent.z)) <= 0.0) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  const int axis =
      extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  const std::uint32_t mid = begin + (end - begin) / 2;
  // Sort a permutation, then apply it to triangles and centroids together.
  std::vector<std::uint32_t> order(end - begin);
  std::iota(order.begin(), order.end(), begin);
  std::nth_element(
      order.begin(), order.begin() + (mid - begin), order.end(),
      [&](std::uint32_t l, std::uint32_t r) { return centroids[l][axis] < centroids[r][axis]; });
  std::vector<HapticTriangle> tris(order.size());
  std::vector<glm::dvec3> cents(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    tris[i] = triangles_[order[i]];
    cents[i] = centroids[order[i]];
  }
  std::copy(tris.begin(), tris.end(), triangles_.begin() + begin);
  std::copy(cents.begin(), cents.end(), centroids.begin() + begin);
  build(begin, mid, depth + 1, centroids);
  const std::uint32_t right = build(mid, end, depth + 1, centroids);
  nodes_[index].first = right;
  nodes_[index].count = 0;
  return index;
}

ClosestPoint TriangleBvh::closestPoint(const glm::dvec3& p, double radius) const {
  ClosestPoint best;
  if (nodes_.empty() || !(radius >= 0.0)) return best;
  double best2 = radius * radius;
  std::uint32_t stack[kMaxDepth + 2];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (boxDistance2(p, node.lo, node.hi) > best2) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const HapticTriangle& t = triangles_[i];
        const glm::dvec3 q = closestPointOnTriangle(p, t.a, t.b, t.c);
        const double d2 = glm::dot(q - p, q - p);
        if (d2 <= best2) {
          best2 = d2;
          best.found = true;
          best.triangle = i;
          best.point = q;
        }
      }
      continue;
    }
    // Visit the nearer child first (pushed last) so the radius shrinks sooner.
    const std::uint32_t left = std::uint32_t(&node - nodes_.data()) + 1, right = node.first;
    const double dl = boxDistance2(p, nodes_[left].lo, nodes_[left].hi);
    const double dr = boxDistance2(p, nodes_[right].lo, nodes_[right].hi);
    if (dl <= dr) {
      if (dr <= best2) stack[top++] = right;
      if (dl <= best2) stack[top++] = left;
    } else {
      if (dl <= best2) stack[top++] = left;
      if (dr <= best2) stack[top++] = right;
    }
  }
  if (best.found) best.distance = std::sqrt(best2);
  return best;
}

SegmentHit TriangleBvh::firstHit(const glm::dvec3& from, const glm::dvec3& to,
                                 const std::uint32_t* ignore, int ignoreCount) const {
  SegmentHit best;
  if (nodes_.empty()) return best;
  const glm::dvec3 dir = to - from;
  const glm::dvec3 invDir = inverse(dir);
  double tBest = 1.0;
  std::uint32_t stack[kMaxDepth + 2];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t index = stack[--top];
    const Node& node = nodes_[index];
    double tNear = 0.0;
    if (!rayBox(from, invDir, node.lo, node.hi, tBest, tNear)) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        if (std::find(ignore, ignore + ignoreCount, i) != ignore + ignoreCount) continue;
        const HapticTriangle& t = triangles_[i];
        const double s = rayTriangle(from, dir, t.a, t.b, t.c, tBest);
        if (s >= 0.0 && (!best.hit || s < tBest)) {
          tBest = s;
          best.hit = true;
          best.triangle = i;
        }
      }
      continue;
    }
    stack[top++] = node.first;
    stack[top++] = index + 1;
  }
  if (best.hit) {
    best.t = tBest;
    best.point = from + dir * tBest;
  }
  return best;
}

std::uint32_t TriangleBvh::countCrossings(const glm::dvec3& origin,
                                          const glm::dvec3& direction) const {
  std::uint32_t count = 0;
  if (nodes_.empty()) return 0;
  const glm::dvec3 invDir = inverse(direction);
  const double tMax = std::numeric_limits<double>::max();
  std::uint32_t stack[kMaxDepth + 2];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t index = stack[--top];
    const Node& node = nodes_[index];
    double tNear = 0.0;
    if (!rayBox(origin, invDir, node.lo, node.hi, tMax, tNear)) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const HapticTriangle& t = triangles_[i];
        if (rayTriangle(origin, direction, t.a, t.b, t.c, tMax) >= 0.0) ++count;
      }
      continue;
    }
    stack[top++] = node.first;
    stack[top++] = index + 1;
  }
  return count;
}

ClosestPoint TriangleBvh::closestPointBruteForce(const glm::dvec3& p, double radius) const {
  ClosestPoint best;
  double best2 = radius * radius;
  for (std::uint32_t i = 0; i < triangles_.size(); ++i) {
    const HapticTriangle& t = triangles_[i];
    const glm::dvec3 q = closestPointOnTriangle(p, t.a, t.b, t.c);
    const double d2 = glm::dot(q - p, q - p);
    if (d2 <= best2) {
      best2 = d2;
      best.found = true;
      best.triangle = i;
      best.point = q;
    }
  }
  if (best.found) best.distance = std::sqrt(best2);
  return best;
}

SegmentHit TriangleBvh::firstHitBruteForce(const glm::dvec3& from, const glm::dvec3& to) const {
  SegmentHit best;
  for (std::uint32_t i = 0; i < triangles_.size(); ++i) {
    const HapticTriangle& t = triangles_[i];
    const double s = segmentTriangle(from, to, t.a, t.b, t.c);
    if (s >= 0.0 && (!best.hit || s < best.t)) {
      best.hit = true;
      best.t = s;
      best.triangle = i;
    }
  }
  if (best.hit) best.point = from + (to - from) * best.t;
  return best;
}

}  // namespace sg::haptics
