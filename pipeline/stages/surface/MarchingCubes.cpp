#include "MarchingCubes.h"

#include <algorithm>

#include "MarchingCubesTable.h"

namespace hes::pipeline {

namespace {

// A crossing never sits exactly on a grid point: that would collapse triangles to zero area.
constexpr double kMinFraction = 1e-3;

// One z slice of samples (padding included) and the per-cube-column data derived from it.
struct Slice {
  std::vector<float> values;                 // nx * ny samples, borders stay 0
  std::vector<std::uint8_t> codes;           // per cube column: which of its 4 corners are inside
  std::vector<int> firstCode, lastCode;      // per cube row: span of non-zero codes
  std::vector<std::uint8_t> rowFull;         // per cube row: every code is 15
  std::vector<std::int32_t> xEdges, yEdges;  // vertex ids of the slice's crossed edges
};

class Extraction {
 public:
  Extraction(const VolumeGeometry& geometry, double iso, const glm::ivec3& lo,
             const glm::ivec3& size, const MarchingCubes::SliceSource& source)
      : iso_(iso),
        iso4_(4.0 * iso),
        source_(source),
        nx_(size.x + 2),
        ny_(size.y + 2),
        nz_(size.z + 2),
        table_(MarchingCubesTable::instance()) {
    // Local corner (0, 0, 0) is the padding voxel before the box.
    base_ = geometry.indexToPhysical(glm::dvec3(lo) - 1.0);
    axes_ = geometry.direction * glm::dmat3(geometry.spacing.x, 0, 0, 0, geometry.spacing.y, 0, 0,
                                            0, geometry.spacing.z);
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
  }

  IndexedTriangles run() {
    load(slices_[0], 0);
    for (int z = 0; z + 1 < nz_; ++z) {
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
    return std::move(out_);
  }

 private:
  void load(Slice& s, int z) {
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
  int joinedFaces(int ambiguous, const float* v) const {
    const float sums[6] = {(v[0] + v[2]) + (v[4] + v[6]), (v[1] + v[3]) + (v[5] + v[7]),
                           (v[0] + v[1]) + (v[4] + v[5]), (v[2] + v[3]) + (v[6] + v[7]),
                           (v[0] + v[1]) + (v[2] + v[3]), (v[4] + v[5]) + (v[6] + v[7])};
    int joined = 0;
    for (int f = 0; f < 6; ++f) {
      if (((ambiguous >> f) & 1) && double(sums[f]) > iso4_) joined |= 1 << f;
    }
    return joined;
  }

  void cube(int x, int y, int config) {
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
    for (std::size_t p = 0; p < polygons.size();) {
      const int n = polygons[p];
      const auto fill = static_cast<MarchingCubesTable::Fill>(polygons[p + 1]);
      const std::uint8_t* edges = polygons.data() + p + 2;
      p += 2 + n;
      if (fill == MarchingCubesTable::Fill::Fan) {
        const std::uint32_t apex = vertex(edges[0]);
        for (int i = 1; i + 1 < n; ++i)
          triangle(apex, vertex(edges[i]), vertex(edges[i + 1]));
      } else {
        glm::dvec3 centre(0.0);
        for (int i = 0; i < n; ++i)
          centre += out_.points[vertex(edges[i])];
        const auto c = static_cast<std::uint32_t>(out_.points.size());
        out_.points.push_back(centre / double(n));
        for (int i = 0; i < n; ++i)
          triangle(vertex(edges[i]), vertex(edges[(i + 1) % n]), c);
      }
    }
  }

  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (flip_) std::swap(b, c);
    out_.triangles.push_back({a, b, c});
  }

  // The shared vertex on one edge of cube (x, y, z_), made by whichever cube reaches it first.
  std::int32_t edgeVertex(int x, int y, int edge, const float* v) {
    const auto [low, high] = edgeCorners_[edge];
    const int dx = low & 1, dy = (low >> 1) & 1, dz = (low >> 2) & 1;
    const std::size_t at = std::size_t(y + dy) * nx_ + std::size_t(x + dx);
    // The low slice's edges were made in this layer or the one before; the rest in this layer.
    Slice& s = dz ? *hi_ : *lo_;
    std::int32_t& slot = edge < 4 ? s.xEdges[at] : edge < 8 ? s.yEdges[at] : zEdges_[at];
    if (slot >= (edge < 8 && !dz ? previousLayerStart_ : layerStart_)) return slot;
    const double fraction = std::clamp((iso_ - v[low]) / (double(v[high]) - double(v[low])),
                                       kMinFraction, 1.0 - kMinFraction);
    glm::dvec3 local(x + dx, y + dy, z_ + dz);
    local[edge >> 2] += fraction;
    slot = static_cast<std::int32_t>(out_.points.size());
    out_.points.push_back(base_ + axes_ * local);
    return slot;
  }

  double iso_, iso4_;
  const MarchingCubes::SliceSource& source_;
  int nx_, ny_, nz_;
  const MarchingCubesTable& table_;
  std::array<std::array<int, 2>, MarchingCubesTable::kEdges> edgeCorners_{};
  glm::dvec3 base_{0.0};
  glm::dmat3 axes_{1.0};
  bool flip_ = false;
  Slice slices_[2];
  std::vector<std::int32_t> zEdges_;
  int z_ = 0;
  std::int32_t layerStart_ = 0, previousLayerStart_ = 0;
  Slice* lo_ = nullptr;
  Slice* hi_ = nullptr;
  IndexedTriangles out_;
};

}  // namespace

MarchingCubes::MarchingCubes(const VolumeGeometry& geometry, double isoValue)
    : geometry_(geometry), iso_(isoValue) {}

IndexedTriangles MarchingCubes::extract(const glm::ivec3& lo, const glm::ivec3& size,
                                        const SliceSource& source) const {
  return Extraction(geometry_, iso_, lo, size, source).run();
}

}  // namespace hes::pipeline
