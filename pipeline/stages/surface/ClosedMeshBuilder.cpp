#include "ClosedMeshBuilder.h"

#include <algorithm>
#include <cstdint>

#include "pipeline/volume/LargePageAllocator.h"

namespace hes::pipeline {

sg::ref_ptr<SurfaceMesh> ClosedMeshBuilder::build(const IndexedTriangles& soup,
                                                  std::string& failure) {
  const std::size_t vertexCount = soup.points.size();
  const std::size_t faceCount = soup.triangles.size();
  const std::size_t halfedgeCount = 3 * faceCount;
  constexpr std::uint32_t kNone = UINT32_MAX;
  constexpr const char* kNotTwo =
      "internal error: marching cubes made an edge without exactly two triangles";
  // Half-edge h = 3 t + i runs from corner i of triangle t to corner i + 1.
  const auto& tris = soup.triangles;

  // One buffer for all the work arrays: first touching fresh pages costs more than the work
  // itself on a VM, and a buffer of a few megabytes gets large pages where smaller ones would not.
  VoxelBuffer<std::uint32_t> work(vertexCount + 1 + 3 * halfedgeCount);
  std::uint32_t* firstOut = work.data();            // per vertex: its first slot in out
  std::uint32_t* out = firstOut + vertexCount + 1;  // the half-edges leaving each vertex
  std::uint32_t* target = out + halfedgeCount;      // where out[k] goes
  std::uint32_t* handle = target + halfedgeCount;   // per half-edge: the OpenMesh half-edge

  for (const auto& t : tris) {
    for (const std::uint32_t v : t) {
      if (v >= vertexCount) {
        failure = "internal error: a triangle names a vertex that does not exist";
        return nullptr;
      }
      ++firstOut[v];
    }
  }
  // Running sums make firstOut[v] the end of v's slots; filling backwards walks it to the start.
  for (std::size_t v = 0; v < vertexCount; ++v) {
    if (firstOut[v] == 0) {
      failure = "internal error: a vertex belongs to no triangle";
      return nullptr;
    }
    if (v > 0) firstOut[v] += firstOut[v - 1];
  }
  firstOut[vertexCount] = std::uint32_t(halfedgeCount);
  for (std::size_t t = faceCount; t-- > 0;) {
    for (int i = 2; i >= 0; --i) {
      const std::uint32_t k = --firstOut[tris[t][i]];
      out[k] = std::uint32_t(3 * t + i);
      target[k] = tris[t][(i + 1) % 3];
    }
  }

  // Pair each half-edge with the one running back; each pair becomes one edge, numbered in the
  // order of its first half-edge. A second a -> b shows up as a second b -> a or as a b -> a that
  // is already taken, so only the way back needs searching.
  std::fill(handle, handle + halfedgeCount, kNone);
  std::uint32_t edgeCount = 0;
  for (std::size_t t = 0; t < faceCount; ++t) {
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t h = std::uint32_t(3 * t + i);
      if (handle[h] != kNone) continue;
      const std::uint32_t a = tris[t][i], b = tris[t][(i + 1) % 3];
      std::uint32_t match = kNone;
      int matches = 0;
      for (std::uint32_t k = firstOut[b]; k < firstOut[b + 1]; ++k) {
        if (target[k] == a) {
          match = out[k];
          ++matches;
        }
      }
      if (matches != 1 || match == h || handle[match] != kNone) {
        failure = kNotTwo;
        return nullptr;
      }
      handle[h] = 2 * edgeCount;
      handle[match] = 2 * edgeCount + 1;
      ++edgeCount;
    }
  }

  auto surface = SurfaceMesh::create();
  TriMesh& mesh = surface->mesh;
  mesh.resize(vertexCount, edgeCount, faceCount);
  for (std::size_t v = 0; v < vertexCount; ++v) {
    const glm::dvec3& p = soup.points[v];
    mesh.set_point(TriMesh::VertexHandle(int(v)), TriMesh::Point(p.x, p.y, p.z));
    mesh.set_halfedge_handle(TriMesh::VertexHandle(int(v)),
                             TriMesh::HalfedgeHandle(int(handle[out[firstOut[v]]])));
  }
  for (std::size_t t = 0; t < faceCount; ++t) {
    const TriMesh::FaceHandle face{int(t)};
    const std::uint32_t* h = handle + 3 * t;
    mesh.set_halfedge_handle(face, TriMesh::HalfedgeHandle(int(h[0])));
    for (int i = 0; i < 3; ++i) {
      const TriMesh::HalfedgeHandle heh{int(h[i])};
      mesh.set_vertex_handle(heh, TriMesh::VertexHandle(int(tris[t][(i + 1) % 3])));
      mesh.set_face_handle(heh, face);
      mesh.set_next_halfedge_handle(heh, TriMesh::HalfedgeHandle(int(h[(i + 1) % 3])));
    }
  }

  // Round each vertex: from an outgoing half-edge, the previous one in its triangle, reversed, is
  // the next outgoing one. One cycle through all of them is a disc; fewer is a pinched vertex.
  for (std::size_t v = 0; v < vertexCount; ++v) {
    const std::uint32_t valence = firstOut[v + 1] - firstOut[v];
    const TriMesh::HalfedgeHandle start = mesh.halfedge_handle(TriMesh::VertexHandle(int(v)));
    TriMesh::HalfedgeHandle h = start;
    std::uint32_t steps = 0;
    do {
      h = mesh.opposite_halfedge_handle(mesh.prev_halfedge_handle(h));
      ++steps;
    } while (h != start && steps <= valence);
    if (steps != valence) {
      failure = "internal error: marching cubes made a vertex shared by separate fans";
      return nullptr;
    }
  }
  return surface;
}

}  // namespace hes::pipeline
