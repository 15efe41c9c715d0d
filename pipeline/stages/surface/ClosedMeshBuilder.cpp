#include "ClosedMeshBuilder.h"

#include <algorithm>
#include <cstdint>

#include "pipeline/volume/LargePageAllocator.h"

namespace hes::pipeline {

namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

// Writes the half-edge structure: halfedgeIds[3 t + i] is the OpenMesh half-edge of corner i to
// i + 1 of triangle t, leaving(v) one half-edge 3 t + i that leaves v.
template <class Leaving>
sg::ref_ptr<SurfaceMesh> writeMesh(const IndexedTriangles& soup, const std::uint32_t* halfedgeIds,
                                   std::uint32_t edgeCount, const Leaving& leaving,
                                   std::string& failure) {
  const std::size_t vertexCount = soup.points.size();
  const std::size_t faceCount = soup.triangles.size();
  const auto& tris = soup.triangles;
  auto surface = SurfaceMesh::create();
  TriMesh& mesh = surface->mesh;
  mesh.resize(vertexCount, edgeCount, faceCount);
  for (std::size_t v = 0; v < vertexCount; ++v) {
    const std::uint32_t h = leaving(v);
    if (h == kNone) {
      failure = "internal error: a vertex belongs to no triangle";
      return nullptr;
    }
    const glm::dvec3& p = soup.points[v];
    mesh.set_point(TriMesh::VertexHandle(int(v)), TriMesh::Point(p.x, p.y, p.z));
    mesh.set_halfedge_handle(TriMesh::VertexHandle(int(v)),
                             TriMesh::HalfedgeHandle(int(halfedgeIds[h])));
  }
  for (std::size_t t = 0; t < faceCount; ++t) {
    const TriMesh::FaceHandle face{int(t)};
    const std::uint32_t* h = halfedgeIds + 3 * t;
    mesh.set_halfedge_handle(face, TriMesh::HalfedgeHandle(int(h[0])));
    for (int i = 0; i < 3; ++i) {
      const TriMesh::HalfedgeHandle heh{int(h[i])};
      mesh.set_vertex_handle(heh, TriMesh::VertexHandle(int(tris[t][(i + 1) % 3])));
      mesh.set_face_handle(heh, face);
      mesh.set_next_halfedge_handle(heh, TriMesh::HalfedgeHandle(int(h[(i + 1) % 3])));
    }
  }
  return surface;
}

// Writes marching cubes' vertices (those numbered from firstOwn on: the others belong to the slab
// before) and triangles at their final places, each vertex's half-edge being the last one to
// leave it. Slabs touch disjoint parts of the mesh, so they can be written at once.
template <class VertexId>
bool writePaired(const IndexedTriangles& part, const VertexId& vertexId, std::uint32_t firstOwn,
                 std::uint32_t firstFace, std::uint32_t halfedgeIdOffset, TriMesh& mesh,
                 std::string& failure) {
  const std::size_t vertexCount = mesh.n_vertices();
  for (std::uint32_t v = 0; v < part.points.size(); ++v) {
    const std::uint32_t id = vertexId(v);
    if (id < firstOwn) continue;
    if (id >= vertexCount) {
      failure = "internal error: a marching cubes vertex has no place in the mesh";
      return false;
    }
    const glm::dvec3& p = part.points[v];
    mesh.set_point(TriMesh::VertexHandle(int(id)), TriMesh::Point(p.x, p.y, p.z));
  }
  for (std::size_t t = 0; t < part.triangles.size(); ++t) {
    const TriMesh::FaceHandle face{int(firstFace + t)};
    const std::uint32_t* ids = part.halfedgeIds.data() + 3 * t;
    const TriMesh::HalfedgeHandle h[3] = {TriMesh::HalfedgeHandle(int(ids[0] + halfedgeIdOffset)),
                                          TriMesh::HalfedgeHandle(int(ids[1] + halfedgeIdOffset)),
                                          TriMesh::HalfedgeHandle(int(ids[2] + halfedgeIdOffset))};
    std::uint32_t corner[3];
    for (int i = 0; i < 3; ++i) {
      corner[i] = vertexId(part.triangles[t][i]);
      if (corner[i] >= vertexCount) {
        failure = "internal error: a triangle names a vertex that does not exist";
        return false;
      }
    }
    mesh.set_halfedge_handle(face, h[0]);
    for (int i = 0; i < 3; ++i) {
      mesh.set_vertex_handle(h[i], TriMesh::VertexHandle(int(corner[(i + 1) % 3])));
      mesh.set_face_handle(h[i], face);
      mesh.set_next_halfedge_handle(h[i], h[(i + 1) % 3]);
      if (corner[i] >= firstOwn)
        mesh.set_halfedge_handle(TriMesh::VertexHandle(int(corner[i])), h[i]);
    }
  }
  return true;
}

bool pairingMatches(const IndexedTriangles& part) {
  return part.halfedgeIds.size() == 3 * part.triangles.size();
}

// Marching cubes paired the half-edges as it made them: check that the pairing covers the
// triangles it came with, then write. A closed marching cubes surface needs no fan check: the
// four cubes round a crossed grid edge each hold one polygon through its vertex, and their
// polygons join across the four faces round that edge into one ring.
sg::ref_ptr<SurfaceMesh> buildPaired(const IndexedTriangles& soup, std::string& failure) {
  if (!soup.pairingFailure.empty()) {
    failure = soup.pairingFailure;
    return nullptr;
  }
  if (!pairingMatches(soup) || 2 * std::size_t(soup.edgeCount) != soup.halfedgeIds.size()) {
    failure = "internal error: the marching cubes pairing does not match its triangles";
    return nullptr;
  }
  auto surface = SurfaceMesh::create();
  surface->mesh.resize(soup.points.size(), soup.edgeCount, soup.triangles.size());
  if (!writePaired(
          soup, [](std::uint32_t v) { return v; }, 0, 0, 0, surface->mesh, failure)) {
    return nullptr;
  }
  return surface;
}

}  // namespace

sg::ref_ptr<SurfaceMesh> ClosedMeshBuilder::build(const SlabbedTriangles& slabs,
                                                  std::string& failure) {
  if (!slabs.failure.empty()) {
    failure = slabs.failure;
    return nullptr;
  }
  std::size_t halfedges = 0;
  for (const auto& slab : slabs.slabs) {
    if (!pairingMatches(slab)) {
      failure = "internal error: the marching cubes pairing does not match its triangles";
      return nullptr;
    }
    halfedges += slab.halfedgeIds.size();
  }
  if (2 * std::size_t(slabs.edgeCount) != halfedges) {
    failure = "internal error: the marching cubes pairing does not match its triangles";
    return nullptr;
  }
  auto surface = SurfaceMesh::create();
  surface->mesh.resize(slabs.vertexCount, slabs.edgeCount, slabs.triangleCount);
  std::vector<std::string> failures(slabs.slabs.size());
  MarchingCubes::forEachSlab(slabs.slabs.size(), [&](std::size_t s) {
    writePaired(
        slabs.slabs[s], [&](std::uint32_t v) { return slabs.vertexId(s, v); },
        slabs.vertexOffset[s], slabs.triangleOffset[s], slabs.halfedgeIdOffset[s], surface->mesh,
        failures[s]);
  });
  for (const auto& f : failures) {
    if (!f.empty()) {
      failure = f;
      return nullptr;
    }
  }
  return surface;
}

sg::ref_ptr<SurfaceMesh> ClosedMeshBuilder::build(const IndexedTriangles& soup,
                                                  std::string& failure) {
  if (!soup.halfedgeIds.empty() || !soup.pairingFailure.empty()) return buildPaired(soup, failure);
  const std::size_t vertexCount = soup.points.size();
  const std::size_t faceCount = soup.triangles.size();
  const std::size_t halfedgeCount = 3 * faceCount;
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

  auto surface = writeMesh(
      soup, handle, edgeCount, [&](std::size_t v) { return out[firstOut[v]]; }, failure);
  if (!surface) return nullptr;
  const TriMesh& mesh = surface->mesh;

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
