#include "Quadric.h"

#include <algorithm>
#include <cmath>

namespace hes::pipeline {

Quadric Quadric::plane(const OpenMesh::Vec3d& n, double d, double w) {
  Quadric q;
  q.a00 = w * n[0] * n[0];
  q.a01 = w * n[0] * n[1];
  q.a02 = w * n[0] * n[2];
  q.a11 = w * n[1] * n[1];
  q.a12 = w * n[1] * n[2];
  q.a22 = w * n[2] * n[2];
  q.b0 = w * d * n[0];
  q.b1 = w * d * n[1];
  q.b2 = w * d * n[2];
  q.c = w * d * d;
  return q;
}

Quadric& Quadric::operator+=(const Quadric& q) {
  a00 += q.a00;
  a01 += q.a01;
  a02 += q.a02;
  a11 += q.a11;
  a12 += q.a12;
  a22 += q.a22;
  b0 += q.b0;
  b1 += q.b1;
  b2 += q.b2;
  c += q.c;
  return *this;
}

double Quadric::error(const OpenMesh::Vec3d& p) const {
  const double x = p[0], y = p[1], z = p[2];
  const double e = x * (a00 * x + 2.0 * (a01 * y + a02 * z + b0)) +
                   y * (a11 * y + 2.0 * (a12 * z + b1)) + z * (a22 * z + 2.0 * b2) + c;
  return std::max(e, 0.0);  // rounding can take a zero error just below zero
}

std::optional<OpenMesh::Vec3d> Quadric::minimiser() const {
  // Cramer's rule through the cofactors of the symmetric A.
  const double c00 = a11 * a22 - a12 * a12;
  const double c01 = a02 * a12 - a01 * a22;
  const double c02 = a01 * a12 - a02 * a11;
  const double det = a00 * c00 + a01 * c01 + a02 * c02;
  // Scale-free test: the determinant against the cube of A's size. Planes that are nearly
  // parallel give a determinant far below it, and a minimiser that rounding throws far away.
  const double size = std::abs(a00) + std::abs(a11) + std::abs(a22);
  if (!(std::abs(det) > 1e-7 * size * size * size)) return std::nullopt;
  const double c11 = a00 * a22 - a02 * a02;
  const double c12 = a01 * a02 - a00 * a12;
  const double c22 = a00 * a11 - a01 * a01;
  const double inv = -1.0 / det;
  return OpenMesh::Vec3d(inv * (c00 * b0 + c01 * b1 + c02 * b2),
                         inv * (c01 * b0 + c11 * b1 + c12 * b2),
                         inv * (c02 * b0 + c12 * b1 + c22 * b2));
}

}  // namespace hes::pipeline
