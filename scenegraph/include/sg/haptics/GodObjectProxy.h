#pragma once

#include <cstdint>
#include <glm/glm.hpp>

#include "sg/haptics/TriangleBvh.h"

namespace sg::haptics {

struct ProxyState {
  glm::dvec3 proxy{0.0};
  bool contact = false;
  int constraints = 0;         // planes the proxy rests on (0 to 3)
  double penetration = 0.0;    // |tip - proxy| in contact, scene units
  glm::dvec3 normal{0.0};      // unit, from the tip toward the proxy (the force's direction)
  std::uint32_t triangle = 0;  // the first constraint's triangle (its material applies)
};

// The god-object of Zilles and Salisbury (1995) on a triangle mesh. In free space the proxy is
// the tip. Each update it moves from where it was toward the tip in straight segments, each
// tested against the BVH; a triangle the segment crosses stops it just short (at `offset` off the
// plane) and becomes a constraint plane; the goal is then the point nearest the tip that keeps
// to the constraint planes (up to three, the subset that is active chosen exactly). Because the
// proxy only ever moves along segments that cross nothing, it never passes through the surface,
// however fast the tip moves. No allocation.
class GodObjectProxy {
 public:
  static constexpr int kMaxConstraints = 3;
  static constexpr int kMaxIterations = 8;
  static constexpr int kMaxPasses = 3;

  // `offset`: how far off a surface the proxy rests, in scene units (keeps rounding from letting
  // it sink through); small against the triangles' size.
  explicit GodObjectProxy(double offset = 1e-4) : offset_(offset) {}

  void reset(const glm::dvec3& position);
  const ProxyState& update(const TriangleBvh& bvh, const glm::dvec3& tip);
  const ProxyState& state() const { return state_; }

 private:
  struct Plane {
    glm::dvec3 n{0.0};
    double c = 0.0;  // feasible side: dot(n, x) >= c
    std::uint32_t triangle = 0;
  };
  // The point nearest `tip` on the feasible side of every plane; `active` the planes it lies on.
  bool goal(const Plane* planes, int count, const glm::dvec3& tip, glm::dvec3& out,
            int& active) const;

  double offset_;
  ProxyState state_;
};

}  // namespace sg::haptics
