#pragma once

#include <cstddef>
#include <functional>
#include <glm/glm.hpp>
#include <string>

#include "pipeline/mesh/SurfaceMesh.h"
#include "pipeline/volume/Volume.h"
#include "sg/core/ref_ptr.h"

namespace hes::pipeline {

// Marching cubes in the manner of flying edges (Schroeder, Maynard and Geveci, 2015): a pass
// counts, per row of cubes, the vertices, triangles and mesh edges the row will make; running sums
// give every row its first ids; a last pass writes each row's part of the OpenMesh half-edge
// structure at those ids, rows in parallel. Which cube numbers what is fixed by position (see
// FlyingEdgesCases), so nothing is searched, merged or renumbered, and the mesh comes out the same
// however many threads made it.
//
// The grid is padded with one sample of outside (0) all round so that the surface closes where
// the inside reaches the grid's border. Inside is value > iso. An ambiguous face joins its inside
// corners when the average of its four values is above the iso value, which both cubes sharing
// the face decide alike: the result is a closed, consistently oriented 2-manifold with outward
// normals, in patient millimetres. An empty result is a mesh without faces.
class FlyingEdges {
 public:
  // Fills the samples of box slice k: row j of the slice starts at `samples + j * rowStride` and
  // holds box size x values. Asked for in increasing k.
  using SliceSource = std::function<void(int k, float* samples, std::ptrdiff_t rowStride)>;
  // A fresh source for each run of slices, which may run on its own thread.
  using SourceFactory = std::function<SliceSource()>;

  // The surface of the mask's non-zero voxels, at `iso` of the way from an outside voxel's
  // centre (0) to an inside one's (1), read straight from the mask.
  static sg::ref_ptr<SurfaceMesh> extractMask(const LabelVolume& mask, double iso,
                                              std::string& failure);

  // The surface of a field sampled over the box [lo, lo + size) of `geometry`'s voxel indices (it
  // may reach past the grid), at level iso.
  static sg::ref_ptr<SurfaceMesh> extractField(const VolumeGeometry& geometry, double iso,
                                               const glm::ivec3& lo, const glm::ivec3& size,
                                               const SourceFactory& sources, std::string& failure);
};

}  // namespace hes::pipeline
