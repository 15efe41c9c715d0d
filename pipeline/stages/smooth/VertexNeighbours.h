#pragma once

#include <cstdint>
#include <vector>

#include "EdgeQuads.h"

namespace hes::pipeline::smooth {

// Every vertex's edges in flat arrays (compressed rows), rebuilt from the edge quads whenever
// flips changed the topology: the Laplacian's hot loop then reads plain indices. The edges of
// vertex i are edge[k] for offsets[i] <= k < offsets[i + 1]; the quad gives the neighbour (the
// other end) and the two opposite vertices the cotangent weights need.
class VertexNeighbours {
 public:
  // Reuses the arrays' storage.
  void build(const EdgeQuads& edges, std::size_t vertexCount);

  std::size_t vertexCount() const { return offsets.empty() ? 0 : offsets.size() - 1; }

  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> edge;
  // Border vertices of an open mesh stay where they are, so that the hole does not shrink.
  std::vector<std::uint8_t> fixed;

 private:
  std::vector<std::uint32_t> cursor_;
};

}  // namespace hes::pipeline::smooth
