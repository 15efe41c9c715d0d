#include "sg/haptics/GodObjectProxy.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace sg::haptics {

namespace {

// Projection of tip onto the planes of `subset` (bit i: plane i), as tip + sum mu_i n_i with
// the planes' equations met exactly; false if their normals are (nearly) dependent.
template <typename PlaneT>
bool project(const PlaneT* planes, int count, unsigned subset, const glm::dvec3& tip,
             glm::dvec3& out) {
  const PlaneT* chosen[3];
  int k = 0;
  for (int i = 0; i < count; ++i)
    if (subset & (1u << i)) chosen[k++] = &planes[i];
  if (k == 0) {
    out = tip;
    return true;
  }
  double r[3];
  for (int i = 0; i < k; ++i)
    r[i] = chosen[i]->c - glm::dot(chosen[i]->n, tip);
  if (k == 1) {
    out = tip + chosen[0]->n * r[0];
    return true;
  }
  if (k == 2) {
    const double g = glm::dot(chosen[0]->n, chosen[1]->n);
    const double det = 1.0 - g * g;
    if (det < 1e-10) return false;
    const double mu0 = (r[0] - g * r[1]) / det, mu1 = (r[1] - g * r[0]) / det;
    out = tip + chosen[0]->n * mu0 + chosen[1]->n * mu1;
    return true;
  }
  const glm::dmat3 n(chosen[0]->n, chosen[1]->n, chosen[2]->n);  // columns
  const double det = glm::determinant(n);
  if (std::abs(det) < 1e-6) return false;
  // Three independent planes meet in one point x: transpose(n) x = c.
  const glm::dvec3 c(chosen[0]->c, chosen[1]->c, chosen[2]->c);
  out = glm::inverse(glm::transpose(n)) * c;
  return true;
}

}  // namespace

void GodObjectProxy::reset(const glm::dvec3& position) {
  state_ = ProxyState{};
  state_.proxy = position;
}

bool GodObjectProxy::goal(const Plane* planes, int count, const glm::dvec3& tip, glm::dvec3& out,
                          int& active) const {
  // At most 8 subsets: the nearest feasible projection is the constrained optimum.
  bool found = false;
  double best = 0.0;
  for (unsigned subset = 0; subset < (1u << count); ++subset) {
    glm::dvec3 x;
    if (!project(planes, count, subset, tip, x)) continue;
    bool feasible = true;
    for (int i = 0; i < count && feasible; ++i)
      feasible = glm::dot(planes[i].n, x) >= planes[i].c - 1e-9 * (1.0 + std::abs(planes[i].c));
    if (!feasible) continue;
    const double d = glm::dot(x - tip, x - tip);
    if (!found || d < best) {
      found = true;
      best = d;
      out = x;
      active = std::popcount(subset);
    }
  }
  return found;
}

const ProxyState& GodObjectProxy::update(const TriangleBvh& bvh, const glm::dvec3& tip) {
  Plane planes[kMaxConstraints];
  std::uint32_t ignore[kMaxConstraints];
  int count = 0, active = 0;
  glm::dvec3 p = state_.proxy;
  // Sliding along a plane past a convex edge leaves the proxy in the air above the next face;
  // another pass from there (constraints gathered afresh) lets it settle onto that face within
  // the same tick instead of over the next few.
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    const glm::dvec3 passStart = p;
    count = 0;
    active = 0;
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
      glm::dvec3 g;
      if (!goal(planes, count, tip, g, active)) break;  // stay where it is: always safe
      if (glm::dot(g - p, g - p) <= 1e-24) {
        p = g;
        break;
      }
      const SegmentHit hit = bvh.firstHit(p, g, ignore, count);
      if (!hit.hit) {
        p = g;
        break;
      }
      const HapticTriangle& t = bvh.triangles()[hit.triangle];
      glm::dvec3 n = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
      if (glm::dot(n, p - t.a) < 0.0) n = -n;  // toward the side the proxy is on
      const glm::dvec3 dir = g - p;
      const double length = glm::length(dir);
      const double cosine = std::abs(glm::dot(n, dir)) / length;
      const double back = offset_ / std::max(cosine, 1e-9) / length;
      p += dir * std::max(0.0, hit.t - back);
      if (count == kMaxConstraints) break;  // a fourth plane: rest here
      planes[count] = {n, glm::dot(n, t.a) + offset_, hit.triangle};
      ignore[count] = hit.triangle;
      ++count;
    }
    if (count == 0 || glm::dot(p - passStart, p - passStart) <= 1e-20) break;
  }
  state_.proxy = p;
  state_.constraints = std::min(active, count);
  state_.contact = count > 0 && active > 0;
  if (state_.contact) {
    const glm::dvec3 d = p - tip;
    state_.penetration = glm::length(d);
    state_.normal = state_.penetration > 0.0 ? d / state_.penetration : planes[0].n;
    state_.triangle = planes[0].triangle;
  } else {
    state_.penetration = 0.0;
    state_.normal = glm::dvec3(0.0);
  }
  return state_;
}

}  // namespace sg::haptics
