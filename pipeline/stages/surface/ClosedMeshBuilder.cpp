#include "ClosedMeshBuilder.h"

#include <cstdint>
#include <vector>

namespace hes::pipeline {

sg::ref_ptr<SurfaceMesh> ClosedMeshBuilder::build(const IndexedTriangles& soup,
                                                  std::string& failure) {
  const std::size_t vertexCount = soup.points.size();
  const std::size_t halfedgeCount = 3 * soup.triangles.size();
  // Half-edge h = 3 t + i runs from corner i of triangle t to corner i + 1.
  const auto from = [&](std::size_t h) { return soup.triangles[h / 3][h % 3]; };
  const auto to = [&](std::size_t h) { return soup.triangles[h / 3][(h % 3 + 1) % 3]; };
  const auto previous = [](std::size_t h) { return h - h % 3 + (h % 3 + 2) % 3; };

  // The half-edges leaving each vertex, grouped by vertex.
  std::vector<std::uint32_t> firstOut(vertexCount + 1, 0);
  for (const auto& t : soup.triangles) {
    for (const std::uint32_t v : t) {
      if (v >= vertexCount) {
        failure = "internal error: a triangle names a vertex that does not exist";
        return nullptr;
      }
      ++firstOut[v + 1];
    }
  }
  for (std::size_t v = 0; v < vertexCount; ++v) {
    if (firstOut[v + 1] == 0) {
      failure = "internal error: a vertex belongs to no triangle";
      return nullptr;
    }
    firstOut[v + 1] += firstOut[v];
  }
  std::vector<std::uint32_t> out(halfedgeCount);
  {
    std::vector<std::uint32_t> fill(firstOut.begin(), firstOut.end() - 1);
    for (std::size_t h = 0; h < halfedgeCount; ++h)
      out[fill[from(h)]++] = std::uint32_t(h);
  }

  // Pair each half-edge with the one running back; each pair becomes one edge.
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> opposite(halfedgeCount, kNone);
  std::vector<std::uint32_t> handle(halfedgeCount);  // the OpenMesh half-edge index
  std::size_t edgeCount = 0;
  for (std::size_t h = 0; h < halfedgeCount; ++h) {
    if (opposite[h] != kNone) continue;
    const std::uint32_t a = from(h), b = to(h);
    std::uint32_t match = kNone;
    int forward = 0;
    for (std::uint32_t k = firstOut[b]; k < firstOut[b + 1]; ++k) {
      if (to(out[k]) == a) {
        if (match != kNone)
          match = kNone - 1;  // two: a complex edge
        else
          match = out[k];
      }
    }
    for (std::uint32_t k = firstOut[a]; k < firstOut[a + 1]; ++k)
      forward += to(out[k]) == b;
    if (match >= kNone - 1 || forward != 1 || opposite[match] != kNone) {
      failure = "internal error: marching cubes made an edge without exactly two triangles";
      return nullptr;
    }
    opposite[h] = match;
    opposite[match] = std::uint32_t(h);
    handle[h] = std::uint32_t(2 * edgeCount);
    handle[match] = std::uint32_t(2 * edgeCount + 1);
    ++edgeCount;
  }

  // Round each vertex: from an outgoing half-edge, the previous one in its triangle, reversed, is
  // the next outgoing one. One cycle through all of them is a disc; fewer is a pinched vertex.
  for (std::size_t v = 0; v < vertexCount; ++v) {
    const std::uint32_t start = out[firstOut[v]];
    std::uint32_t h = start, steps = 0;
    do {
      h = opposite[previous(h)];
      ++steps;
    } while (h != start && steps <= firstOut[v + 1] - firstOut[v]);
    if (steps != firstOut[v + 1] - firstOut[v]) {
      failure = "internal error: marching cubes made a vertex shared by separate fans";
      return nullptr;
    }
  }

  auto surface = SurfaceMesh::create();
  TriMesh& mesh = surface->mesh;
  mesh.resize(vertexCount, edgeCount, soup.triangles.size());
  for (std::size_t v = 0; v < vertexCount; ++v) {
    const glm::dvec3& p = soup.points[v];
    mesh.set_point(TriMesh::VertexHandle(int(v)), TriMesh::Point(p.x, p.y, p.z));
    mesh.set_halfedge_handle(TriMesh::VertexHandle(int(v)),
                             TriMesh::HalfedgeHandle(int(handle[out[firstOut[v]]])));
  }
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const TriMesh::FaceHandle face{int(t)};
    mesh.set_halfedge_handle(face, TriMesh::HalfedgeHandle(int(handle[3 * t])));
    for (std::size_t i = 0; i < 3; ++i) {
      const std::size_t h = 3 * t + i, next = 3 * t + (i + 1) % 3;
      const TriMesh::HalfedgeHandle heh{int(handle[h])};
      mesh.set_vertex_handle(heh, TriMesh::VertexHandle(int(to(h))));
      mesh.set_face_handle(heh, face);
      mesh.set_next_halfedge_handle(heh, TriMesh::HalfedgeHandle(int(handle[next])));
    }
  }
  return surface;
}

}  // namespace hes::pipeline
