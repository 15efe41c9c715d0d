#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "MarchingCubes.h"
#include "MarchingCubesTable.h"

namespace hes::pipeline {

// Marching cubes over the cube layers [zBegin, zEnd) of a padded box (layer z lies between
// padded sample slices z and z + 1; the box's own slice k is padded slice k + 1). Layers are
// independent but for the plane where one slab meets the next: a slab after the first makes
// the vertices of its first plane again and cannot pair the half-edges on that plane's cube
// faces, so it lists both for MarchingCubes to join to the slab before.
class MarchingCubesSlab {
 public:
  static constexpr std::uint32_t kNone = UINT32_MAX;

  MarchingCubesSlab(const VolumeGeometry& geometry, double iso, const glm::ivec3& lo,
                    const glm::ivec3& size, MarchingCubes::SliceSource source, int zBegin,
                    int zEnd);

  void run();

  // The slab's triangles and pairing, in its own numbering.
  IndexedTriangles& output() { return out_; }
  const IndexedTriangles& output() const { return out_; }

  // A vertex on the slab's first plane: its id here, and where it sits (an x edge when !alongY,
  // else a y edge, at padded sample index `at` of the plane).
  struct SeamVertex {
    std::uint32_t id;
    bool alongY;
    std::size_t at;
  };
  // A half-edge on a cube face of the first plane, waiting for its reverse in the slab before.
  struct SeamHalfedge {
    std::uint32_t halfedge, from, to;
    std::size_t column;
  };
  const std::vector<SeamVertex>& seamVertices() const { return seamVertices_; }
  const std::vector<SeamHalfedge>& seamHalfedges() const { return seamHalfedges_; }

  // For the slab after this one: the id of the vertex this slab made on an edge of its last
  // plane (kNone when there is none), and the half-edge it left on the +z face of a cube
  // column of its last layer running from vertex `from` (kNone when there is none).
  std::uint32_t lastPlaneVertex(bool alongY, std::size_t at) const;
  std::uint32_t takeLastLayerHalfedge(std::size_t column, std::uint32_t from);

 private:
  // One z slice of samples (padding included) and the per-cube-column data derived from it. In
  // the cached allocator like the output: from glibc, a slab's 2 MB of them were fresh pages
  // each run.
  struct Slice {
    McBuffer<float> values;                 // nx * ny samples, borders stay 0
    McBuffer<std::uint8_t> codes;           // per cube column: which of its 4 corners are in
    McBuffer<int> firstCode, lastCode;      // per cube row: span of non-zero codes
    McBuffer<std::uint8_t> rowFull;         // per cube row: every code is 15
    McBuffer<std::int32_t> xEdges, yEdges;  // vertex ids of the slice's crossed edges
  };
  // Boundary edges of a cube's polygons lie on its faces, where the neighbour across the face
  // draws the same segment the other way. A cube leaves its half-edges on its +x, +y and +z
  // faces here, and the neighbour after it takes them: at most two segments cross a face.
  struct FaceSlot {
    std::uint32_t from[2] = {kNone, kNone};
    std::uint32_t halfedge[2] = {kNone, kNone};
  };

  void load(Slice& s, int z);
  int joinedFaces(int ambiguous, const float* v) const;
  void cube(int x, int y, int config);
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  void pair(std::uint32_t a, std::uint32_t b);
  void fail(const char* why);
  void onFace(std::uint32_t h, std::uint32_t from, std::uint32_t to, int face, int x, int y);
  std::int32_t edgeVertex(int x, int y, int edge, const float* v);

  double iso_, iso4_;
  MarchingCubes::SliceSource source_;
  int nx_, ny_, nz_;
  int zBegin_, zEnd_;
  const MarchingCubesTable& table_;
  std::array<std::array<int, 2>, MarchingCubesTable::kEdges> edgeCorners_{};
  std::array<std::array<std::int8_t, MarchingCubesTable::kEdges>, MarchingCubesTable::kEdges>
      sharedFace_{};
  glm::dvec3 base_{0.0};
  glm::dmat3 axes_{1.0};
  bool flip_ = false;
  Slice slices_[2];
  McBuffer<std::int32_t> zEdges_;
  McBuffer<FaceSlot> xFaces_, yFaces_, zFaces_[2];
  int z_ = 0;
  std::int32_t layerStart_ = 0, previousLayerStart_ = 0;
  Slice* lo_ = nullptr;
  Slice* hi_ = nullptr;
  IndexedTriangles out_;
  std::vector<SeamVertex> seamVertices_;
  std::vector<SeamHalfedge> seamHalfedges_;
};

}  // namespace hes::pipeline
