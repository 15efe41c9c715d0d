#include "MarchingCubesTable.h"

#include <algorithm>
#include <cstdlib>

namespace hes::pipeline {

int MarchingCubesTable::edgeBetween(int cornerA, int cornerB) {
  const int low = std::min(cornerA, cornerB);
  switch (cornerA ^ cornerB) {
    case 1:  // along x: the edge is named by the lower corner's y and z
      return (low >> 1) & 3;
    case 2:  // along y: by x and z
      return 4 + ((low & 1) | ((low >> 1) & 2));
    case 4:  // along z: by x and y
      return 8 + (low & 3);
    default:
      std::abort();  // not neighbours: a bug in the table construction
  }
}

std::array<int, 2> MarchingCubesTable::edgeCorners(int edge) {
  const int k = edge & 3;
  switch (edge >> 2) {
    case 0: {
      const int low = k << 1;
      return {low, low | 1};
    }
    case 1: {
      const int low = (k & 1) | ((k & 2) << 1);
      return {low, low | 2};
    }
    default:
      return {k, k | 4};
  }
}

int MarchingCubesTable::edgeFaces(int edge) {
  const auto [low, high] = edgeCorners(edge);
  int faces = 0;
  for (int f = 0; f < kFaces; ++f) {
    const auto& q = kFaceCorners[f];
    if (std::find(q.begin(), q.end(), low) != q.end() &&
        std::find(q.begin(), q.end(), high) != q.end()) {
      faces |= 1 << f;
    }
  }
  return faces;
}

const MarchingCubesTable& MarchingCubesTable::instance() {
  static const MarchingCubesTable table;
  return table;
}

MarchingCubesTable::MarchingCubesTable() {
  for (int config = 0; config < 256; ++config) {
    int ambiguous = 0;
    for (int f = 0; f < kFaces; ++f) {
      const auto& q = kFaceCorners[f];
      const bool a = (config >> q[0]) & 1, b = (config >> q[1]) & 1;
      const bool c = (config >> q[2]) & 1, d = (config >> q[3]) & 1;
      if (a == c && b == d && a != b) ambiguous |= 1 << f;
    }
    ambiguousFaces_[config] = static_cast<std::uint8_t>(ambiguous);
    for (int joined = 0; joined < 64; ++joined) {
      if ((joined & ~ambiguous) == 0) {
        build(config, joined);
      } else {
        entries_[config * 64 + joined] = entries_[config * 64 + (joined & ambiguous)];
      }
    }
  }
}

void MarchingCubesTable::build(int config, int joinedFaces) {
  // Per face, segments run with the inside on their left seen from outside the cube, so each
  // crossed edge starts exactly one segment (on one of its faces) and ends one (on the other).
  std::array<int, kEdges> next;
  next.fill(-1);
  const auto link = [&](int from, int to) {
    if (next[from] != -1) std::abort();
    next[from] = to;
  };
  const auto inside = [config](int corner) { return ((config >> corner) & 1) != 0; };
  for (int f = 0; f < kFaces; ++f) {
    const auto& q = kFaceCorners[f];
    const bool joinInside = ((ambiguousFaces_[config] & joinedFaces) >> f) & 1;
    for (int i = 0; i < 4; ++i) {
      const int prev = q[(i + 3) % 4], here = q[i], after = q[(i + 1) % 4];
      if (joinInside) {
        // Each outside corner is cut off on its own; the inside wraps round it.
        if (!inside(here)) link(edgeBetween(prev, here), edgeBetween(here, after));
      } else if (inside(here) && !inside(after)) {
        // Leaving a run of inside corners: the segment goes back to where the run began.
        int start = i;
        while (inside(q[(start + 3) % 4]) && (start + 3) % 4 != i)
          start = (start + 3) % 4;
        link(edgeBetween(here, after), edgeBetween(q[(start + 3) % 4], q[start]));
      }
    }
  }

  Entry& entry = entries_[config * 64 + joinedFaces];
  entry.begin = static_cast<std::uint32_t>(data_.size());
  std::array<bool, kEdges> done{};
  for (int first = 0; first < kEdges; ++first) {
    if (next[first] == -1 || done[first]) continue;
    std::vector<int> loop;
    for (int e = first; !done[e]; e = next[e]) {
      if (next[e] == -1) std::abort();
      done[e] = true;
      loop.push_back(e);
    }
    // Traced with the inside on the left of every face segment, a loop winds with its normal
    // pointing into the inside: reverse it to face outward.
    std::reverse(loop.begin(), loop.end());
    const int n = static_cast<int>(loop.size());
    // A fan's diagonals must not lie on a cube face; find an apex whose diagonals do not.
    int apex = -1;
    for (int a = 0; a < n && apex < 0; ++a) {
      bool ok = true;
      for (int i = 2; i < n - 1 && ok; ++i) {
        ok = (edgeFaces(loop[a]) & edgeFaces(loop[(a + i) % n])) == 0;
      }
      if (ok) apex = a;
    }
    data_.push_back(static_cast<std::uint8_t>(n));
    data_.push_back(static_cast<std::uint8_t>(apex >= 0 ? Fill::Fan : Fill::Centroid));
    for (int i = 0; i < n; ++i) {
      data_.push_back(static_cast<std::uint8_t>(loop[(std::max(apex, 0) + i) % n]));
    }
  }
  entry.size = static_cast<std::uint8_t>(data_.size() - entry.begin);
}

}  // namespace hes::pipeline
