#include "TileFrames.h"

#include <algorithm>
#include <unordered_map>

#include "pipeline/texture/TextureTile.h"

namespace hes::pipeline {
namespace {

glm::dvec2 corner(int k) {
  return TextureTile::toTileSpace(TextureTile::kCornersUv[std::size_t(k)]);
}
glm::dvec2 perp(const glm::dvec2& v) {
  return {-v.y, v.x};
}
double cross(const glm::dvec2& a, const glm::dvec2& b) {
  return a.x * b.y - a.y * b.x;
}
int cornerOf(const glm::uvec3& t, std::uint32_t v) {
  return t.x == v ? 0 : (t.y == v ? 1 : (t.z == v ? 2 : -1));
}

}  // namespace

TileFrames::TileFrames(const LowPolyTriangles& lpm) : lpm_(lpm) {
  neighbours_.assign(lpm.size(), {-1, -1, -1});
  std::unordered_map<std::uint64_t, std::uint32_t> open;  // directed edge -> 3 * triangle + k
  open.reserve(3 * lpm.size());
  for (std::uint32_t t = 0; t < lpm.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint64_t a = lpm.triangles[t][k], b = lpm.triangles[t][(k + 1) % 3];
      open.emplace((a << 32) | b, 3 * t + std::uint32_t(k));
    }
  for (std::uint32_t t = 0; t < lpm.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint64_t a = lpm.triangles[t][k], b = lpm.triangles[t][(k + 1) % 3];
      auto it = open.find((b << 32) | a);
      if (it != open.end()) neighbours_[t][std::size_t(k)] = std::int32_t(it->second / 3);
    }
}

TileIsometry TileFrames::edgeMap(std::uint32_t from, int edge) const {
  std::uint32_t to = std::uint32_t(neighbours_[from][std::size_t(edge)]);
  const glm::uvec3& f = lpm_.triangles[from];
  const glm::uvec3& t = lpm_.triangles[to];
  std::uint32_t a = f[edge], b = f[(edge + 1) % 3];
  int fa = edge, fb = (edge + 1) % 3, fd = (edge + 2) % 3;
  int ta = cornerOf(t, a), tb = cornerOf(t, b), tc = 3 - ta - tb;
  // Orthonormal frames along the shared edge: the neighbour's tile lies on its third corner's
  // side, and must land on the side opposite `to`'s third corner.
  glm::dvec2 ep = corner(fb) - corner(fa), eq = corner(tb) - corner(ta);
  double sp = cross(ep, corner(fd) - corner(fa)) > 0.0 ? 1.0 : -1.0;
  double sq = cross(eq, corner(tc) - corner(ta)) > 0.0 ? -1.0 : 1.0;
  glm::dmat2 mp(ep, sp * perp(ep)), mq(eq, sq * perp(eq));
  TileIsometry iso;
  iso.rotation = mq * glm::transpose(mp);
  iso.shift = corner(ta) - iso.rotation * corner(fa);
  return iso;
}

std::optional<TileIsometry> TileFrames::map(std::uint32_t from, std::uint32_t to) const {
  if (from == to) return TileIsometry{};
  const glm::uvec3& f = lpm_.triangles[from];
  for (int k = 0; k < 3; ++k)
    if (neighbours_[from][std::size_t(k)] == std::int32_t(to)) return edgeMap(from, k);
  // A shared vertex: walk its fan both ways, keep the shorter path.
  for (int c = 0; c < 3; ++c) {
    std::uint32_t v = f[c];
    if (cornerOf(lpm_.triangles[to], v) < 0) continue;
    std::optional<TileIsometry> best;
    std::size_t bestSteps = 0;
    for (int direction = 0; direction < 2; ++direction) {
      TileIsometry iso;
      std::uint32_t at = from;
      for (std::size_t steps = 1; steps <= 64; ++steps) {
        int k = cornerOf(lpm_.triangles[at], v);
        // Edge (k, k+1) leaves v one way round, edge (k+2, k) the other.
        int edge = direction == 0 ? k : (k + 2) % 3;
        std::int32_t next = neighbours_[at][std::size_t(edge)];
        if (next < 0 || std::uint32_t(next) == from) break;
        iso = edgeMap(at, edge).after(iso);
        at = std::uint32_t(next);
        if (at == to) {
          if (!best || steps < bestSteps) {
            best = iso;
            bestSteps = steps;
          }
          break;
        }
      }
    }
    if (best) return best;
  }
  return std::nullopt;
}

std::vector<std::uint32_t> TileFrames::fan(std::uint32_t start, std::uint32_t vertex) const {
  std::vector<std::uint32_t> out{start};
  std::uint32_t at = start;
  for (std::size_t guard = 0; guard < 256; ++guard) {
    int k = cornerOf(lpm_.triangles[at], vertex);
    std::int32_t next = neighbours_[at][std::size_t(k)];
    if (next < 0) return {};
    if (std::uint32_t(next) == start) return out;
    at = std::uint32_t(next);
    out.push_back(at);
  }
  return {};
}

TileIsometry TileFrames::walk(std::uint32_t to, std::uint32_t vertex, int direction,
                              std::size_t steps) const {
  // Walk from `to` towards the source, then invert: isometries compose as we step outward, the
  // source's tile lands in `to`'s by the inverse of the outward chain.
  TileIsometry outward;  // `to`'s tile space -> the current triangle's
  std::uint32_t at = to;
  for (std::size_t s = 0; s < steps; ++s) {
    int k = cornerOf(lpm_.triangles[at], vertex);
    int edge = direction == 0 ? k : (k + 2) % 3;
    outward = edgeMap(at, edge).after(outward);
    at = std::uint32_t(neighbours_[at][std::size_t(edge)]);
  }
  TileIsometry inverse;
  inverse.rotation = glm::transpose(outward.rotation);
  inverse.shift = -(inverse.rotation * outward.shift);
  return inverse;
}

std::optional<TileIsometry> TileFrames::map(std::uint32_t from, std::uint32_t to,
                                            const std::array<std::int32_t, 3>& occupied) const {
  // Here `to` is the face's triangle and `from` a corner's; fans are listed around `to`.
  if (from == to) return TileIsometry{};
  for (int k = 0; k < 3; ++k)
    if (neighbours_[to][std::size_t(k)] == std::int32_t(from)) return map(from, to);
  for (int c = 0; c < 3; ++c) {
    std::uint32_t v = lpm_.triangles[to][c];
    if (cornerOf(lpm_.triangles[from], v) < 0) continue;
    std::vector<std::uint32_t> ring = fan(to, v);
    auto at = std::find(ring.begin(), ring.end(), from);
    if (at == ring.end()) return map(from, to);
    std::size_t n = ring.size(), position = std::size_t(at - ring.begin());
    std::vector<bool> taken(n, false);
    taken[0] = taken[position] = true;
    for (std::int32_t t : occupied) {
      auto it = t >= 0 ? std::find(ring.begin(), ring.end(), std::uint32_t(t)) : ring.end();
      if (it != ring.end()) taken[std::size_t(it - ring.begin())] = true;
    }
    // The largest run of free positions; the cut lies inside it.
    std::size_t bestStart = n, bestLength = 0;
    for (std::size_t i = 1; i <= n; ++i) {
      if (!taken[i - 1] || (i < n && taken[i])) continue;
      std::size_t length = 0;
      while (i + length < n && !taken[i + length])
        ++length;
      if (length > bestLength) {
        bestLength = length;
        bestStart = i;
      }
    }
    // Positions before the gap are reached walking forward, those after it walking back.
    if (position < bestStart) return walk(to, v, 0, position);
    return walk(to, v, 1, n - position);
  }
  return std::nullopt;
}

}  // namespace hes::pipeline
