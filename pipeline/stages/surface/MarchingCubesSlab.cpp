#include "MarchingCubesSlab.h"

#include <algorithm>
#include <bit>
#include <utility>

namespace hes::pipeline {

namespace {

// A crossing never sits exactly on a grid point: that would collapse triangles to zero area.
constexpr double kMinFraction = 1e-3;

}  // namespace

MarchingCubesSlab::MarchingCubesSlab(const VolumeGeometry& geometry, double iso,
                                     const glm::ivec3& lo, const glm::ivec3& size,
                                     MarchingCubes::SliceSource source, int zBegin, int zEnd)
    : iso_(iso),
      iso4_(4.0 * iso),
      source_(std::move(source)),
      nx_(size.x + 2),
      ny_(size.y + 2),
      nz_(size.z + 2),
      zBegin_(zBegin),
      zEnd_(zEnd),
      table_(MarchingCubesTable::instance()) {
  // Local corner (0, 0, 0) is the padding voxel before the box.
  base_ = geometry.indexToPhysical(glm::dvec3(lo) - 1.0);
  axes_ = geometry.direction *
          glm::dmat3(geometry.spacing.x, 0, 0, 0, geometry.spacing.y, 0, 0, 0, geometry.spacing.z);
  flip_ = glm::determinant(axes_) < 0.0;
  const std::size_t n = std::size_t(nx_) * std::size_t(ny_);
  const std::size_t cubes = std::size_t(nx_ - 1) * std::size_t(ny_ - 1);
  for (Slice& s : slices_) {
    s.values.assign(n, 0.0f);
    s.codes.assign(cubes, 0);
    s.firstCode.assign(ny_ - 1, 0);
    s.lastCode.assign(ny_ - 1, -1);
    s.rowFull.assign(ny_ - 1, 0);
    s.xEdges.assign(n, -1);
    s.yEdges.assign(n, -1);
  }
  zEdges_.assign(n, -1);
  // Looked up for every vertex: a copy here saves a call each time.
  for (int e = 0; e < MarchingCubesTable::kEdges; ++e)
    edgeCorners_[e] = MarchingCubesTable::edgeCorners(e);
  for (int a = 0; a < MarchingCubesTable::kEdges; ++a) {
    for (int b = 0; b < MarchingCubesTable::kEdges; ++b) {
      const int common =
          a == b ? 0 : MarchingCubesTable::edgeFaces(a) & MarchingCubesTable::edgeFaces(b);
      sharedFace_[a][b] =
          static_cast<std::int8_t>(common ? std::countr_zero(unsigned(common)) : -1);
    }
  }
  // An x face waits for the next cube of its row, a y face for the next row (two rows by
  // parity), a z face for the next layer (two layers by parity).
  xFaces_.resize(std::size_t(nx_));
  yFaces_.resize(2 * std::size_t(nx_));
  zFaces_[0].resize(n);
  zFaces_[1].resize(n);
}

void MarchingCubesSlab::run() {
  load(slices_[zBegin_ & 1], zBegin_);
  for (int z = zBegin_; z < zEnd_; ++z) {
    z_ = z;
    lo_ = &slices_[z & 1];
    hi_ = &slices_[(z + 1) & 1];
    load(*hi_, z + 1);
    // Instead of clearing the id arrays, ids made before the layers that own a slot are stale.
    previousLayerStart_ = layerStart_;
    layerStart_ = static_cast<std::int32_t>(out_.points.size());
    const int cx = nx_ - 1;
    for (int y = 0; y + 1 < ny_; ++y) {
      if (lo_->rowFull[y] && hi_->rowFull[y]) continue;
      const int x0 = std::min(lo_->firstCode[y], hi_->firstCode[y]);
      const int x1 = std::max(lo_->lastCode[y], hi_->lastCode[y]);
      const std::uint8_t* codesLo = lo_->codes.data() + std::size_t(y) * cx;
      const std::uint8_t* codesHi = hi_->codes.data() + std::size_t(y) * cx;
      for (int x = x0; x <= x1; ++x) {
        const int config = codesLo[x] | (codesHi[x] << 4);
        if (config != 0 && config != 255) cube(x, y, config);
      }
    }
  }
}

void MarchingCubesSlab::load(Slice& s, int z) {
  if (z == 0 || z == nz_ - 1) {
    std::fill(s.values.begin(), s.values.end(), 0.0f);
  } else {
    // Only the interior is written: the one-sample border stays outside.
    source_(z - 1, s.values.data() + nx_ + 1, nx_);
  }
  const int cx = nx_ - 1;
  const float iso = static_cast<float>(iso_);
  for (int y = 0; y + 1 < ny_; ++y) {
    const float* a = s.values.data() + std::size_t(y) * nx_;
    const float* b = a + nx_;
    std::uint8_t* codes = s.codes.data() + std::size_t(y) * cx;
    // Branch-free, so that the compiler vectorises it; the spans are found afterwards.
    for (int x = 0; x < cx; ++x) {
      codes[x] = static_cast<std::uint8_t>((a[x] > iso) | ((a[x + 1] > iso) << 1) |
                                           ((b[x] > iso) << 2) | ((b[x + 1] > iso) << 3));
    }
    const std::uint8_t* end = codes + cx;
    const std::uint8_t* first = std::find_if(static_cast<const std::uint8_t*>(codes), end,
                                             [](std::uint8_t c) { return c != 0; });
    int last = -1;
    if (first != end) {
      const std::uint8_t* back = end - 1;
      while (*back == 0)
        --back;
      last = int(back - codes);
    }
    s.firstCode[y] = int(first - codes);
    s.lastCode[y] = last;
    s.rowFull[y] = std::all_of(static_cast<const std::uint8_t*>(codes), end,
                               [](std::uint8_t c) { return c == 15; })
                       ? 1
                       : 0;
  }
}

// Exact float comparisons below are deliberate: both cubes that share a face must compute the
// same sum from the same values in the same order.
int MarchingCubesSlab::joinedFaces(int ambiguous, const float* v) const {
  const float sums[6] = {(v[0] + v[2]) + (v[4] + v[6]), (v[1] + v[3]) + (v[5] + v[7]),
                         (v[0] + v[1]) + (v[4] + v[5]), (v[2] + v[3]) + (v[6] + v[7]),
                         (v[0] + v[1]) + (v[2] + v[3]), (v[4] + v[5]) + (v[6] + v[7])};
  int joined = 0;
  for (int f = 0; f < 6; ++f) {
    if (((ambiguous >> f) & 1) && double(sums[f]) > iso4_) joined |= 1 << f;
  }
  return joined;
}

void MarchingCubesSlab::cube(int x, int y, int config) {
  float v[8];
  const std::size_t i00 = std::size_t(y) * nx_ + x;
  const float* a = lo_->values.data();
  const float* b = hi_->values.data();
  v[0] = a[i00];
  v[1] = a[i00 + 1];
  v[2] = a[i00 + nx_];
  v[3] = a[i00 + nx_ + 1];
  v[4] = b[i00];
  v[5] = b[i00 + 1];
  v[6] = b[i00 + nx_];
  v[7] = b[i00 + nx_ + 1];
  const int ambiguous = table_.ambiguousFaces(config);
  const auto polygons = table_.polygons(config, ambiguous ? joinedFaces(ambiguous, v) : 0);
  std::int32_t ids[MarchingCubesTable::kEdges];
  std::fill(std::begin(ids), std::end(ids), -1);
  const auto vertex = [&](int edge) {
    if (ids[edge] < 0) ids[edge] = edgeVertex(x, y, edge, v);
    return static_cast<std::uint32_t>(ids[edge]);
  };
  std::uint32_t corner[MarchingCubesTable::kEdges];
  for (std::size_t p = 0; p < polygons.size();) {
    const int n = polygons[p];
    const auto fill = static_cast<MarchingCubesTable::Fill>(polygons[p + 1]);
    const std::uint8_t* edges = polygons.data() + p + 2;
    p += 2 + n;
    for (int i = 0; i < n; ++i)
      corner[i] = vertex(edges[i]);
    const auto t0 = static_cast<std::uint32_t>(out_.triangles.size());
    // Half-edge numbers below follow triangle(): flipping swaps a triangle's last two corners,
    // which turns each half-edge around and moves it to another corner.
    if (fill == MarchingCubesTable::Fill::Fan) {
      for (int i = 1; i + 1 < n; ++i)
        triangle(corner[0], corner[i], corner[i + 1]);
      out_.halfedgeIds.resize(3 * out_.triangles.size(), kNone);
      for (int j = 0; j + 3 < n; ++j) {  // the diagonal from corner 0 to corner j + 2
        const std::uint32_t ha = 3 * (t0 + j), hb = 3 * (t0 + j + 1);
        flip_ ? pair(ha + 0, hb + 2) : pair(ha + 2, hb + 0);
      }
      const std::uint32_t last = 3 * (t0 + std::uint32_t(n) - 3);
      // Polygon side i runs from corner i to i + 1, or back when flipped.
      const auto side = [&](std::uint32_t h, int i, int j) {
        flip_ ? onFace(h, corner[j], corner[i], sharedFace_[edges[i]][edges[j]], x, y)
              : onFace(h, corner[i], corner[j], sharedFace_[edges[i]][edges[j]], x, y);
      };
      side(flip_ ? 3 * t0 + 2 : 3 * t0 + 0, 0, 1);
      for (int j = 0; j + 2 < n; ++j)
        side(3 * (t0 + j) + 1, j + 1, j + 2);
      side(flip_ ? last + 0 : last + 2, n - 1, 0);
    } else {
      glm::dvec3 centre(0.0);
      for (int i = 0; i < n; ++i)
        centre += out_.points[corner[i]];
      const auto c = static_cast<std::uint32_t>(out_.points.size());
      out_.points.push_back(centre / double(n));
      for (int i = 0; i < n; ++i)
        triangle(corner[i], corner[(i + 1) % n], c);
      out_.halfedgeIds.resize(3 * out_.triangles.size(), kNone);
      for (int j = 0; j < n; ++j) {  // the spoke from the centre to corner j + 1
        const std::uint32_t ha = 3 * (t0 + j), hb = 3 * (t0 + (j + 1) % n);
        flip_ ? pair(ha + 1, hb + 0) : pair(ha + 1, hb + 2);
        const int k = (j + 1) % n;
        flip_ ? onFace(ha + 2, corner[k], corner[j], sharedFace_[edges[j]][edges[k]], x, y)
              : onFace(ha + 0, corner[j], corner[k], sharedFace_[edges[j]][edges[k]], x, y);
      }
    }
  }
}

void MarchingCubesSlab::triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (flip_) std::swap(b, c);
  out_.triangles.push_back({a, b, c});
}

void MarchingCubesSlab::pair(std::uint32_t a, std::uint32_t b) {
  const std::uint32_t e = out_.edgeCount++;
  out_.halfedgeIds[a] = 2 * e;
  out_.halfedgeIds[b] = 2 * e + 1;
}

void MarchingCubesSlab::fail(const char* why) {
  if (out_.pairingFailure.empty()) out_.pairingFailure = why;
}

// Half-edge h lies on face f of cube (x, y): the neighbour across a -x, -y or -z face
// came first and left the reverse half-edge; a +x, +y or +z face waits for the neighbour.
void MarchingCubesSlab::onFace(std::uint32_t h, std::uint32_t from, std::uint32_t to, int face,
                               int x, int y) {
  // x and y rather than the column index: dividing by the row length for every segment cost a
  // good part of the pairing.
  const std::size_t column = std::size_t(y) * std::size_t(nx_) + std::size_t(x);
  FaceSlot* slot = nullptr;
  switch (face) {
    case 0:
      slot = &xFaces_[std::size_t(x)];
      break;
    case 1:
      slot = &xFaces_[std::size_t(x) + 1];
      break;
    case 2:
      slot = &yFaces_[std::size_t((y + 1) & 1) * std::size_t(nx_) + std::size_t(x)];
      break;
    case 3:
      slot = &yFaces_[std::size_t(y & 1) * std::size_t(nx_) + std::size_t(x)];
      break;
    case 4:
      if (z_ == zBegin_ && zBegin_ > 0) {
        seamHalfedges_.push_back({h, from, to, column});
        return;
      }
      slot = &zFaces_[(z_ + 1) & 1][column];
      break;
    case 5:
      slot = &zFaces_[z_ & 1][column];
      break;
    default:
      fail("internal error: a polygon edge of marching cubes lies on no cube face");
      return;
  }
  if ((face & 1) == 0) {
    for (int k = 0; k < 2; ++k) {
      if (slot->from[k] == to) {
        pair(slot->halfedge[k], h);
        slot->from[k] = kNone;
        return;
      }
    }
    fail("internal error: a cube face segment of marching cubes has no neighbour");
    return;
  }
  const int k = slot->from[0] == kNone ? 0 : 1;
  if (slot->from[k] != kNone) {
    fail("internal error: more than two marching cubes segments on one cube face");
    return;
  }
  slot->from[k] = from;
  slot->halfedge[k] = h;
}

// The shared vertex on one edge of cube (x, y, z_), made by whichever cube reaches it first.
std::int32_t MarchingCubesSlab::edgeVertex(int x, int y, int edge, const float* v) {
  const auto [low, high] = edgeCorners_[edge];
  const int dx = low & 1, dy = (low >> 1) & 1, dz = (low >> 2) & 1;
  const std::size_t at = std::size_t(y + dy) * nx_ + std::size_t(x + dx);
  // The low slice's edges were made in this layer or the one before; the rest in this layer.
  Slice& s = dz ? *hi_ : *lo_;
  std::int32_t& slot = edge < 4 ? s.xEdges[at] : edge < 8 ? s.yEdges[at] : zEdges_[at];
  if (slot >= (edge < 8 && !dz ? previousLayerStart_ : layerStart_)) return slot;
  const double fraction = std::clamp((iso_ - v[low]) / (double(v[high]) - double(v[low])),
                                     kMinFraction, 1.0 - kMinFraction);
  // Selected, not indexed: writing one lane of a vector in memory and reading it whole stalls.
  const int axis = edge >> 2;
  const glm::dvec3 local(x + dx + (axis == 0 ? fraction : 0.0),
                         y + dy + (axis == 1 ? fraction : 0.0),
                         z_ + dz + (axis == 2 ? fraction : 0.0));
  slot = static_cast<std::int32_t>(out_.points.size());
  out_.points.push_back(base_ + axes_ * local);
  if (z_ == zBegin_ && zBegin_ > 0 && edge < 8 && !dz) {
    seamVertices_.push_back({std::uint32_t(slot), edge >= 4, at});
  }
  return slot;
}

std::uint32_t MarchingCubesSlab::lastPlaneVertex(bool alongY, std::size_t at) const {
  const Slice& last = slices_[zEnd_ & 1];
  const std::int32_t id = alongY ? last.yEdges[at] : last.xEdges[at];
  // Made in the last layer, or it is a stale id of an earlier plane in the same slot.
  return id >= layerStart_ ? std::uint32_t(id) : kNone;
}

std::uint32_t MarchingCubesSlab::takeLastLayerHalfedge(std::size_t column, std::uint32_t from) {
  FaceSlot& slot = zFaces_[(zEnd_ - 1) & 1][column];
  for (int k = 0; k < 2; ++k) {
    if (slot.from[k] == from) {
      slot.from[k] = kNone;
      return slot.halfedge[k];
    }
  }
  return kNone;
}

}  // namespace hes::pipeline
