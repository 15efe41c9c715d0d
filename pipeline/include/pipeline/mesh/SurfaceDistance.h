#pragma once

#include "pipeline/mesh/SurfaceMesh.h"
#include "sg/nodes/Geometry.h"

namespace hes::pipeline {

// How far one surface lies from another, in mm: for every triangle of `from` the distance of its
// centroid to the nearest point of `to`, weighted by the triangle's area (so a finely meshed
// corner does not count more than a coarse flank).
struct SurfaceDistance {
  double mean = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

SurfaceDistance surfaceDistance(const TriMesh& from, const TriMesh& to);
// The same from a scene graph geometry's triangles (a textured mesh whose vertices are split).
SurfaceDistance surfaceDistance(const sg::Geometry& from, const TriMesh& to);

// The volume a closed, outward-facing mesh encloses, in mm^3, summed about `centre`: a point near
// the mesh, so that patient coordinates far from the origin cost no precision.
double enclosedVolumeMm3(const TriMesh& mesh, const TriMesh::Point& centre);
// The same in ml, about the mesh's first vertex.
double enclosedVolumeMl(const TriMesh& mesh);

}  // namespace hes::pipeline
