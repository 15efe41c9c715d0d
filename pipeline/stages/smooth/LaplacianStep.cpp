#include "LaplacianStep.h"

#include <algorithm>
#include <cmath>

#include "ParallelRange.h"

namespace hes::pipeline::smooth {
namespace {

using Point = TriMesh::Point;

// Below this a round costs well under a millisecond and a thread would not pay for itself.
constexpr std::size_t kVerticesForThreads = 20000;

// cot of the angle at `apex` in triangle (apex, i, j), from |u x v|^2 = |u|^2 |v|^2 - (u.v)^2
// (one square root, no cross product). The floor on sin^2 bounds |cot| by 1000, so a sliver
// or two coincident points give a large but finite weight, never inf or NaN.
inline double cotangentAt(const Point& apex, const Point& i, const Point& j) {
  const Point u = i - apex;
  const Point v = j - apex;
  const double uu = OpenMesh::dot(u, u);
  const double vv = OpenMesh::dot(v, v);
  const double d = OpenMesh::dot(u, v);
  const double uv = uu * vv;
  if (!(uv > 0.0)) return 0.0;
  const double sin2 = std::max(uv - d * d, 1e-6 * uv);
  return d / std::sqrt(sin2);
}

void uniformRange(const VertexNeighbours& ring, const EdgeQuad* quads, double factor,
                  const Point* in, Point* out, std::size_t begin, std::size_t end) {
  const std::uint32_t* offsets = ring.offsets.data();
  const std::uint32_t* edge = ring.edge.data();
  for (std::size_t i = begin; i < end; ++i) {
    const std::uint32_t first = offsets[i], last = offsets[i + 1];
    const Point p = in[i];
    if (ring.fixed[i] || first == last) {
      out[i] = p;
      continue;
    }
    // The sum of the ring's points: p_j = p_p + p_q - p_i saves a branch per neighbour.
    Point sum(0.0, 0.0, 0.0);
    for (std::uint32_t k = first; k < last; ++k) {
      const EdgeQuad& e = quads[edge[k]];
      sum += in[e.p] + in[e.q];
    }
    const double n = double(last - first);
    out[i] = p + (factor / n) * (sum - (n + n) * p);
  }
}

void cotangentRange(const VertexNeighbours& ring, const EdgeQuad* quads, double factor,
                    const Point* in, Point* out, std::size_t begin, std::size_t end) {
  const std::uint32_t* offsets = ring.offsets.data();
  const std::uint32_t* edge = ring.edge.data();
  for (std::size_t i = begin; i < end; ++i) {
    const std::uint32_t first = offsets[i], last = offsets[i + 1];
    const Point p = in[i];
    if (ring.fixed[i] || first == last) {
      out[i] = p;
      continue;
    }
    Point weighted(0.0, 0.0, 0.0), plain(0.0, 0.0, 0.0);
    double sum = 0.0;
    for (std::uint32_t k = first; k < last; ++k) {
      const EdgeQuad& e = quads[edge[k]];
      const Point& q = in[e.p == i ? e.q : e.p];
      // Fixed vertices are the border ones, so a and b are both there.
      const double w = std::max(cotangentAt(in[e.a], p, q) + cotangentAt(in[e.b], p, q), 0.0);
      const Point d = q - p;
      weighted += w * d;
      plain += d;
      sum += w;
    }
    // A ring whose weights all but vanish (every angle obtuse) would divide noise by noise.
    if (sum > 1e-9) {
      out[i] = p + (factor / sum) * weighted;
    } else {
      out[i] = p + (factor / double(last - first)) * plain;
    }
  }
}

}  // namespace

void laplacianStep(const VertexNeighbours& ring, const EdgeQuads& edges, LaplacianWeights weights,
                   double factor, const Point* in, Point* out) {
  const EdgeQuad* quads = edges.quads.data();
  parallelRange(ring.vertexCount(), kVerticesForThreads, [&](std::size_t begin, std::size_t end) {
    if (weights == LaplacianWeights::Uniform) {
      uniformRange(ring, quads, factor, in, out, begin, end);
    } else {
      cotangentRange(ring, quads, factor, in, out, begin, end);
    }
  });
}

}  // namespace hes::pipeline::smooth
