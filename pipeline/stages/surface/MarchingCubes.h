#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "CachedPageAllocator.h"
#include "pipeline/volume/VolumeGeometry.h"

namespace hes::pipeline {

// An indexed triangle list: one point per crossed grid edge, shared by every cube around it.
struct IndexedTriangles {
  McBuffer<glm::dvec3> points;
  McBuffer<std::array<std::uint32_t, 3>> triangles;

  // Marching cubes knows which two triangles meet at each edge as it makes them, which spares
  // ClosedMeshBuilder its search. Half-edge 3 t + i runs from corner i of triangle t to corner
  // i + 1; halfedgeIds[3 t + i] is its OpenMesh half-edge (2 e or 2 e + 1 of edge e < edgeCount).
  // Empty when made any other way.
  McBuffer<std::uint32_t> halfedgeIds;
  std::uint32_t edgeCount = 0;
  // Why the pairing failed, when it did (a bug, never expected): the builder reports it.
  std::string pairingFailure;
};

// Marching cubes run in slabs of z layers (on several threads), and how the slabs join: each
// slab numbers its vertices, triangles and edges on its own, and a slab after the first makes
// the vertices of the plane it shares with the slab before again.
struct SlabbedTriangles {
  std::vector<IndexedTriangles> slabs;
  // Per slab, the final id of each of its vertices: its own come after the earlier slabs' own
  // (from vertexOffset on), those on its first plane are the slab before's. Empty: own ids
  // plus vertexOffset (the first slab).
  std::vector<std::vector<std::uint32_t>> vertexIds;
  std::vector<std::uint32_t> vertexOffset, triangleOffset, halfedgeIdOffset;
  std::size_t vertexCount = 0, triangleCount = 0;
  std::uint32_t edgeCount = 0;
  std::string failure;

  std::uint32_t vertexId(std::size_t slab, std::uint32_t v) const {
    return vertexIds[slab].empty() ? v + vertexOffset[slab] : vertexIds[slab][v];
  }
  // Concatenated into one list, numbered as one slab would have numbered it (but the edges).
  IndexedTriangles merge() const;
};

// Marching cubes over a box of a scalar field, with one voxel of outside (0) around the box so
// that the surface closes there. Inside is value > iso. Ambiguous faces join their inside corners
// when the face-centre average is above the iso value, which both cubes sharing the face decide
// alike: the result is a closed, consistently oriented 2-manifold with outward normals.
class MarchingCubes {
 public:
  // Fills the samples of box slice k (0 <= k < box size z): row j of the slice starts at
  // `samples + j * rowStride` and holds box size x values. Asked for in increasing k.
  using SliceSource = std::function<void(int k, float* samples, std::ptrdiff_t rowStride)>;
  // A fresh source for each slab, which may run on its own thread.
  using SourceFactory = std::function<SliceSource()>;

  // Points come out in patient millimetres through `geometry` (the grid the box indexes).
  MarchingCubes(const VolumeGeometry& geometry, double isoValue);

  // The box is [lo, lo + size) in the geometry's voxel indices; it may extend past the grid.
  // One slab, on the calling thread.
  IndexedTriangles extract(const glm::ivec3& lo, const glm::ivec3& size,
                           const SliceSource& source) const;

  // In `slabs` slabs (0: as many as the box's depth warrants, whatever the machine, so that the
  // output is the same everywhere), on up to as many threads as the machine has cores.
  // `sliceWork`, when given, is how much surface to expect at each box slice (any measure that
  // grows with it): the slabs then get equal shares of it rather than equal depths.
  SlabbedTriangles extractSlabs(const glm::ivec3& lo, const glm::ivec3& size,
                                const SourceFactory& sources, int slabs = 0,
                                const std::vector<std::uint32_t>& sliceWork = {}) const;

  // Runs body(slab) for every slab, spread over the machine's cores.
  static void forEachSlab(std::size_t slabs, const std::function<void(std::size_t)>& body);

 private:
  VolumeGeometry geometry_;
  double iso_;
};

}  // namespace hes::pipeline
