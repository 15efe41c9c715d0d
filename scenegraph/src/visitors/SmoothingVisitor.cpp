#include "sg/visitors/SmoothingVisitor.h"

#include <bit>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "CreaseSplitter.h"
#include "OsgVectorMath.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"

namespace sg {

void SmoothingVisitor::apply(Group& group) {
  traverse(group);
}
void SmoothingVisitor::apply(Geometry& geometry) {
  smooth(geometry, creaseAngle);
}

namespace {

bool isSurface(PrimitiveMode mode) {
  switch (mode) {
    case PrimitiveMode::Triangles:
    case PrimitiveMode::TriangleStrip:
    case PrimitiveMode::TriangleFan:
    case PrimitiveMode::Quads:
    case PrimitiveMode::QuadStrip:
    case PrimitiveMode::Polygon:
      return true;
    default:
      return false;
  }
}

// A position's bits, with -0 made +0: OSG welds through Vec3's operator<, under which they are
// the same point.
std::uint32_t positionBits(float f) {
  return f == 0.0f ? 0u : std::bit_cast<std::uint32_t>(f);
}

// For every vertex, the id of the group of vertices at exactly its position (ids in order of
// first appearance). An open-addressing hash table: linear in the vertex count.
std::vector<std::uint32_t> weldByPosition(const std::vector<glm::vec3>& vertices,
                                          std::uint32_t& groupCount) {
  std::size_t capacity = 16;
  while (capacity < vertices.size() * 2)
    capacity *= 2;
  constexpr std::uint32_t kEmpty = UINT32_MAX;
  std::vector<std::uint32_t> slots(capacity, kEmpty);  // a representative vertex per group
  std::vector<std::uint32_t> group(vertices.size());
  groupCount = 0;
  for (std::uint32_t i = 0; i < vertices.size(); ++i) {
    const std::uint32_t x = positionBits(vertices[i].x);
    const std::uint32_t y = positionBits(vertices[i].y);
    const std::uint32_t z = positionBits(vertices[i].z);
    std::uint64_t h = (std::uint64_t(x) * 0x9E3779B97F4A7C15ull) ^
                      (std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full) ^
                      (std::uint64_t(z) * 0x165667B19E3779F9ull);
    h ^= h >> 29;
    for (std::size_t slot = h & (capacity - 1);; slot = (slot + 1) & (capacity - 1)) {
      const std::uint32_t other = slots[slot];
      if (other == kEmpty) {
        slots[slot] = i;
        group[i] = groupCount++;
        break;
      }
      const glm::vec3& p = vertices[other];
      if (positionBits(p.x) == x && positionBits(p.y) == y && positionBits(p.z) == z) {
        group[i] = group[other];
        break;
      }
    }
  }
  return group;
}

// Crease angle pi, OSG's "smooth_old": each triangle's unnormalised cross product (so weighted by
// area) is added to every vertex at the position of each of its corners, then normalised.
// Vertices no triangle reaches get a zero normal; degenerate triangles add nothing.
void smoothWelded(Geometry& geometry) {
  bool hasSurface = false;
  for (const auto& set : geometry.primitives)
    hasSurface = hasSurface || isSurface(set.mode);
  if (!hasSurface) return;  // OSG leaves such a geometry alone

  const std::size_t n = geometry.vertices.size();
  std::uint32_t groupCount = 0;
  const std::vector<std::uint32_t> group = weldByPosition(geometry.vertices, groupCount);
  std::vector<glm::vec3> sums(groupCount, glm::vec3(0.0f));
  for (const auto& set : geometry.primitives)
    forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      if (a >= n || b >= n || c >= n) return;  // invalid geometry: ignored, never read
      const glm::vec3 normal =
          osgmath::faceCross(geometry.vertices[a], geometry.vertices[b], geometry.vertices[c]);
      sums[group[a]] += normal;
      sums[group[b]] += normal;
      sums[group[c]] += normal;
    });
  for (auto& sum : sums)
    osgmath::normalize(sum);
  geometry.normals.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    geometry.normals[i] = sums[group[i]];
  geometry.normalBinding = Binding::PerVertex;
}

}  // namespace

void smooth(Geometry& geometry, double creaseAngle) {
  if (geometry.vertices.empty()) return;
  // OSG compares with == too: only exactly pi takes the welded path.
  if (creaseAngle == std::numbers::pi)
    smoothWelded(geometry);
  else
    CreaseSplitter(geometry, creaseAngle).run();
  geometry.dirty();
}

}  // namespace sg
