#pragma once

#include <glm/glm.hpp>

namespace hes::pipeline {

// Moller-Trumbore: origin + t * direction = a + alpha (b - a) + beta (c - a), the paper's
// equations (2)-(12) solved by Cramer's rule. Barycentrics outside [0, 1] are returned as they
// are (a straddling fine triangle uses them); `ok` is false only for a ray parallel to the plane.
struct RayHit {
  double t = 0.0, alpha = 0.0, beta = 0.0;
  bool ok = false;
  // How far inside the triangle the hit lies: the smallest barycentric (negative outside).
  double inside() const {
    double gamma = 1.0 - alpha - beta;
    double m = alpha < beta ? alpha : beta;
    return m < gamma ? m : gamma;
  }
};

inline RayHit intersectRayTriangle(const glm::dvec3& origin, const glm::dvec3& direction,
                                   const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  RayHit hit;
  glm::dvec3 e1 = b - a, e2 = c - a;
  glm::dvec3 pvec = glm::cross(direction, e2);
  double det = glm::dot(e1, pvec);
  if (!(std::abs(det) > 1e-300)) return hit;
  double inv = 1.0 / det;
  glm::dvec3 tvec = origin - a;
  hit.alpha = glm::dot(tvec, pvec) * inv;
  glm::dvec3 qvec = glm::cross(tvec, e1);
  hit.beta = glm::dot(direction, qvec) * inv;
  hit.t = glm::dot(e2, qvec) * inv;
  hit.ok = true;
  return hit;
}

}  // namespace hes::pipeline
