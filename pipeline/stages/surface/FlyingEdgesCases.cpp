#include "FlyingEdgesCases.h"

#include <bit>
#include <cstdlib>

namespace hes::pipeline {

const FlyingEdgesCases& FlyingEdgesCases::instance() {
  static const FlyingEdgesCases cases;
  return cases;
}

FlyingEdgesCases::FlyingEdgesCases() : table_(MarchingCubesTable::instance()) {
  recipes_.resize(256 * 64);
  for (int config = 0; config < 256; ++config) {
    Crossings& c = crossings_[config];
    for (int e = 0; e < kEdges; ++e) {
      const auto [low, high] = MarchingCubesTable::edgeCorners(e);
      if (((config >> low) & 1) != ((config >> high) & 1)) c.edges |= std::uint16_t(1u << e);
    }
    for (int f = 0; f < kFaces; ++f) {
      int crossed = 0;
      for (int e = 0; e < kEdges; ++e) {
        if ((MarchingCubesTable::edgeFaces(e) >> f) & 1) crossed += (c.edges >> e) & 1;
      }
      c.segments[f] = std::uint8_t(crossed / 2);
    }
    const int ambiguous = table_.ambiguousFaces(config);
    // Every subset of the ambiguous faces, the empty one included.
    for (int joined = ambiguous;; joined = (joined - 1) & ambiguous) {
      build(config, joined);
      if (joined == 0) break;
    }
  }
}

void FlyingEdgesCases::build(int config, int joinedFaces) {
  Recipe& r = recipes_[config * 64 + joinedFaces];
  r.firstTriangle = std::uint32_t(triangles_.size());
  r.firstCentroid = std::uint32_t(centroidPolygons_.size());
  const Crossings& crossing = crossings_[config];
  const auto faceSide = [&](int a, int b) -> std::uint8_t {
    const int common = MarchingCubesTable::edgeFaces(a) & MarchingCubesTable::edgeFaces(b);
    if (common == 0) std::abort();  // a polygon side off every face: a bug in the table
    const int f = std::countr_zero(unsigned(common));
    const int slot =
        crossing.segments[f] == 2 && a != kFaceFirstEdge[f] && b != kFaceFirstEdge[f] ? 1 : 0;
    return std::uint8_t(2 * f + slot);
  };
  const auto internal = [&](int edge, int half) {
    return std::uint8_t(kInternal + 2 * (r.internalEdges + edge) + half);
  };
  const auto polygons = table_.polygons(config, joinedFaces);
  for (std::size_t p = 0; p < polygons.size();) {
    const int n = polygons[p];
    const auto fill = static_cast<MarchingCubesTable::Fill>(polygons[p + 1]);
    const std::uint8_t* e = polygons.data() + p + 2;
    p += 2 + std::size_t(n);
    if (fill == MarchingCubesTable::Fill::Fan) {
      // Diagonal d joins triangle d (its side 2) to triangle d + 1 (its side 0).
      for (int j = 0; j + 2 < n; ++j) {
        Triangle t{{e[0], e[j + 1], e[j + 2]}, {}};
        t.side[0] = j == 0 ? faceSide(e[0], e[1]) : internal(j - 1, 1);
        t.side[1] = faceSide(e[j + 1], e[j + 2]);
        t.side[2] = j == n - 3 ? faceSide(e[n - 1], e[0]) : internal(j, 0);
        triangles_.push_back(t);
      }
      r.internalEdges = std::uint8_t(r.internalEdges + n - 3);
    } else {
      // Spoke s, from the centroid to corner s, joins triangle s - 1 (side 1) to s (side 2).
      const auto centroid = std::uint8_t(kCentroid + r.centroids);
      for (int i = 0; i < n; ++i) {
        const int next = (i + 1) % n;
        triangles_.push_back({{e[i], e[next], centroid},
                              {faceSide(e[i], e[next]), internal(next, 0), internal(i, 1)}});
      }
      r.internalEdges = std::uint8_t(r.internalEdges + n);
      centroidPolygons_.push_back(std::uint8_t(n));
      centroidPolygons_.insert(centroidPolygons_.end(), e, e + n);
      ++r.centroids;
    }
  }
  r.triangles = std::uint8_t(triangles_.size() - r.firstTriangle);
}

}  // namespace hes::pipeline
