#pragma once

#include <OpenMesh/Core/Geometry/VectorT.hh>
#include <optional>

namespace hes::pipeline {

// Garland and Heckbert's error quadric (SIGGRAPH 1997): the sum of squared distances to a set of
// planes, Q(p) = p^T A p + 2 b.p + c, kept as the ten distinct entries of the symmetric 4x4 matrix
// so that a mesh's quadrics sit in one flat array.
struct Quadric {
  double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0;  // A = sum w n n^T
  double b0 = 0, b1 = 0, b2 = 0;                                // b = sum w d n
  double c = 0;                                                 // c = sum w d^2

  // The plane n.p + d = 0 (n of unit length), weighted by w (the face's area).
  static Quadric plane(const OpenMesh::Vec3d& n, double d, double w);

  Quadric& operator+=(const Quadric& q);
  Quadric operator+(const Quadric& q) const {
    Quadric r = *this;
    return r += q;
  }

  // The weighted sum of squared distances at p; never negative.
  double error(const OpenMesh::Vec3d& p) const;
  // The p that minimises error(p), from A p = -b; nullopt when A is too close to singular (a
  // flat or cylindrical neighbourhood, where the minimum is a plane or a line, not a point).
  std::optional<OpenMesh::Vec3d> minimiser() const;
};

}  // namespace hes::pipeline
