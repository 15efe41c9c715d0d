#include "sg/nodes/PrimitiveSet.h"

namespace sg {

std::uint64_t triangleCount(const PrimitiveSet& set) {
  const std::uint64_t n = set.size();
  switch (set.mode) {
    case PrimitiveMode::Triangles:
      return n / 3;
    case PrimitiveMode::TriangleStrip:
    case PrimitiveMode::TriangleFan:
    case PrimitiveMode::Polygon:
      return n >= 3 ? n - 2 : 0;
    case PrimitiveMode::Quads:
      return (n / 4) * 2;
    case PrimitiveMode::QuadStrip:
      return n >= 4 ? ((n - 2) / 2) * 2 : 0;
    default:
      return 0;
  }
}

}  // namespace sg
