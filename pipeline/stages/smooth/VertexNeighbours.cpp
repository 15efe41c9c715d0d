#include "VertexNeighbours.h"

namespace hes::pipeline::smooth {

void VertexNeighbours::build(const EdgeQuads& edges, std::size_t vertexCount) {
  const auto& quads = edges.quads;
  offsets.assign(vertexCount + 1, 0);
  fixed.assign(vertexCount, 0);
  // Counting sort of the edges by each end: two passes over the flat quads, no search.
  for (const auto& e : quads) {
    ++offsets[e.p + 1];
    ++offsets[e.q + 1];
    if (e.a == EdgeQuads::kNone || e.b == EdgeQuads::kNone) fixed[e.p] = fixed[e.q] = 1;
  }
  for (std::size_t i = 0; i < vertexCount; ++i)
    offsets[i + 1] += offsets[i];
  edge.resize(2 * quads.size());
  cursor_.assign(offsets.begin(), offsets.end() - 1);
  for (std::size_t k = 0; k < quads.size(); ++k) {
    edge[cursor_[quads[k].p]++] = std::uint32_t(k);
    edge[cursor_[quads[k].q]++] = std::uint32_t(k);
  }
}

}  // namespace hes::pipeline::smooth
