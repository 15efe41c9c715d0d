#pragma once

#include <cmath>
#include <glm/glm.hpp>

// Single-precision vector steps written the way osg::Vec3f does them, operation for operation,
// so that normals (and the crease decisions taken on them) agree with OpenSceneGraph's bit for
// bit rather than to a tolerance.
namespace sg::osgmath {

inline glm::vec3 cross(const glm::vec3& a, const glm::vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline float dot(const glm::vec3& a, const glm::vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

// osg::Vec3f::normalize(): multiplies by the reciprocal; a zero vector stays zero.
inline void normalize(glm::vec3& v) {
  const float norm = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (norm > 0.0f) {
    const float inv = 1.0f / norm;
    v.x *= inv;
    v.y *= inv;
    v.z *= inv;
  }
}

// (v2 - v1) x (v3 - v1): twice the triangle's area along its normal.
inline glm::vec3 faceCross(const glm::vec3& v1, const glm::vec3& v2, const glm::vec3& v3) {
  return cross(v2 - v1, v3 - v1);
}

}  // namespace sg::osgmath
