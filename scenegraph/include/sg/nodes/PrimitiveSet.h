#pragma once

#include <cstdint>
#include <vector>

namespace sg {

// OpenGL's primitive modes, by value, without depending on GL headers.
enum class PrimitiveMode : std::uint32_t {
  Points = 0x0000,
  Lines = 0x0001,
  LineLoop = 0x0002,
  LineStrip = 0x0003,
  Triangles = 0x0004,
  TriangleStrip = 0x0005,
  TriangleFan = 0x0006,
  Quads = 0x0007,
  QuadStrip = 0x0008,
  Polygon = 0x0009,
};

// Either a run of consecutive vertices (first, count) or a list of indices, as osg::DrawArrays
// and osg::DrawElementsUInt.
struct PrimitiveSet {
  PrimitiveMode mode = PrimitiveMode::Triangles;
  std::vector<std::uint32_t> indices;  // empty: an array set
  std::uint32_t first = 0;
  std::uint32_t count = 0;

  static PrimitiveSet elements(PrimitiveMode mode, std::vector<std::uint32_t> indices) {
    PrimitiveSet set;
    set.mode = mode;
    set.indices = std::move(indices);
    return set;
  }
  static PrimitiveSet arrays(PrimitiveMode mode, std::uint32_t first, std::uint32_t count) {
    PrimitiveSet set;
    set.mode = mode;
    set.first = first;
    set.count = count;
    return set;
  }

  bool indexed() const { return !indices.empty(); }
  std::uint32_t size() const { return indexed() ? std::uint32_t(indices.size()) : count; }
  std::uint32_t index(std::uint32_t i) const { return indexed() ? indices[i] : first + i; }
};

// Calls f(a, b, c) for every triangle of a primitive set (strips, fans, quads and polygons are
// split the way OpenGL rasterises them), so code that wants triangles need not know the modes.
template <class F>
void forEachTriangle(const PrimitiveSet& set, F&& f) {
  const std::uint32_t n = set.size();
  switch (set.mode) {
    case PrimitiveMode::Triangles:
      for (std::uint32_t i = 0; i + 2 < n; i += 3)
        f(set.index(i), set.index(i + 1), set.index(i + 2));
      break;
    case PrimitiveMode::TriangleStrip:
      for (std::uint32_t i = 0; i + 2 < n; ++i) {
        if (i % 2 == 0)
          f(set.index(i), set.index(i + 1), set.index(i + 2));
        else
          f(set.index(i), set.index(i + 2), set.index(i + 1));
      }
      break;
    case PrimitiveMode::TriangleFan:
    case PrimitiveMode::Polygon:
      for (std::uint32_t i = 1; i + 1 < n; ++i)
        f(set.index(0), set.index(i), set.index(i + 1));
      break;
    case PrimitiveMode::Quads:
      for (std::uint32_t i = 0; i + 3 < n; i += 4) {
        f(set.index(i), set.index(i + 1), set.index(i + 2));
        f(set.index(i), set.index(i + 2), set.index(i + 3));
      }
      break;
    case PrimitiveMode::QuadStrip:
      for (std::uint32_t i = 0; i + 3 < n; i += 2) {
        f(set.index(i), set.index(i + 1), set.index(i + 2));
        f(set.index(i + 1), set.index(i + 3), set.index(i + 2));
      }
      break;
    default:
      break;
  }
}

// The number of triangles forEachTriangle would produce.
std::uint64_t triangleCount(const PrimitiveSet& set);

}  // namespace sg
