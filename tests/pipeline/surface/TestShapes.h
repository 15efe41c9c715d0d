#pragma once

#include <cstddef>
#include <functional>
#include <glm/glm.hpp>

#include "pipeline/mesh/SurfaceMesh.h"
#include "pipeline/volume/Volume.h"
#include "sg/core/ref_ptr.h"

namespace hes_test {

// A mask of the voxels whose centres, in patient millimetres, satisfy `inside`.
sg::ref_ptr<hes::pipeline::LabelVolume> voxelise(
    const hes::pipeline::VolumeGeometry& grid,
    const std::function<bool(const glm::dvec3& mm)>& inside);

struct MeshStats {
  std::size_t vertices = 0, edges = 0, faces = 0;
  std::size_t boundaryEdges = 0;        // edges with fewer than two faces
  std::size_t nonManifoldVertices = 0;  // vertices whose faces do not form one disc
  std::size_t degenerateFaces = 0;      // area below 1e-9 of the mean
  double area = 0.0;
  double signedVolume = 0.0;  // positive when the faces point outward
  long euler() const { return long(vertices) - long(edges) + long(faces); }
};

MeshStats measure(const hes::pipeline::TriMesh& mesh);

}  // namespace hes_test
