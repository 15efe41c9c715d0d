#include "FlyingEdges.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "CachedPageAllocator.h"
#include "FlyingEdgesCases.h"

namespace hes::pipeline {

namespace {

using Cases = FlyingEdgesCases;

// A crossing never sits exactly on a grid point: that would collapse triangles to zero area.
constexpr double kMinFraction = 1e-3;

// Spreads a column's four corners (rows j/k, j+1/k, j/k+1, j+1/k+1 at one x) to the even corner
// bits of a cube configuration; the next column's go to the odd ones.
constexpr std::array<std::uint8_t, 16> kSpread = [] {
  std::array<std::uint8_t, 16> s{};
  for (int q = 0; q < 16; ++q)
    s[q] = std::uint8_t((q & 1) | ((q & 2) << 1) | ((q & 4) << 2) | ((q & 8) << 3));
  return s;
}();

// What a row makes. Grid row (j, k) owns the points on its x, y and z grid edges (numbered in
// that order); cube row (j, k) owns the segments on its cubes' -x, -y and -z faces, then its
// internal edges, its triangles and its centroids.
struct RowCounts {
  std::uint32_t px = 0, py = 0, pz = 0;
  std::uint32_t fx = 0, fy = 0, fz = 0, internal = 0;
  std::uint32_t triangles = 0, centroids = 0;
};
struct RowStart {
  std::uint32_t point = 0, edge = 0, triangle = 0, centroid = 0;
};

// Per grid row of the padded grid: the first and last inside sample (first = nx, last = -1
// when there is none).
struct Trims {
  McBuffer<std::int32_t> first, last;
};

// A binary mask read where it lies: padded sample (i, j, k) is mask voxel (i - 1, j - 1, k - 1).
// Only valid when no inside voxel touches the grid's x border (the rows are read from one before
// their first inside voxel to one after their last); rows off the grid read zeros.
struct MaskSamples {
  static constexpr bool kValues = false;
  const std::uint8_t* voxels;
  glm::ivec3 dims;
  const std::uint8_t* zeros;  // at least nx + 1
  const std::uint8_t* bits(int j, int k, int from) const {
    if (j < 1 || j > dims.y || k < 1 || k > dims.z) return zeros + from;
    return voxels + (std::size_t(k - 1) * dims.y + std::size_t(j - 1)) * dims.x + (from - 1);
  }
  const float* values(int, int, int) const { return nullptr; }
};

// A padded box of samples and their inside flags.
struct BoxSamples {
  static constexpr bool kValues = true;
  const std::uint8_t* inside;
  const float* samples;
  int nx, ny;
  std::size_t at(int j, int k, int from) const {
    return (std::size_t(k) * ny + std::size_t(j)) * nx + std::size_t(from);
  }
  const std::uint8_t* bits(int j, int k, int from) const { return inside + at(j, k, from); }
  const float* values(int j, int k, int from) const { return samples + at(j, k, from); }
};

template <class Samples>
class Extractor {
 public:
  Extractor(const Samples& samples, const glm::ivec3& padded, const Trims& trims,
            const VolumeGeometry& geometry, const glm::ivec3& boxLo, double iso)
      : s_(samples),
        nx_(padded.x),
        ny_(padded.y),
        nz_(padded.z),
        trims_(trims),
        cases_(Cases::instance()),
        iso_(iso),
        iso4_(4.0 * iso),
        inFraction_(std::clamp(1.0 - iso, kMinFraction, 1.0 - kMinFraction)),
        outFraction_(std::clamp(iso, kMinFraction, 1.0 - kMinFraction)),
        binaryJoined_(iso < 0.5 ? 63 : 0) {
    // Padded corner (0, 0, 0) is the sample before the box.
    base_ = geometry.indexToPhysical(glm::dvec3(boxLo) - 1.0);
    axes_ = geometry.direction * glm::dmat3(geometry.spacing.x, 0, 0, 0, geometry.spacing.y, 0, 0,
                                            0, geometry.spacing.z);
    flip_ = glm::determinant(axes_) < 0.0;
  }

  sg::ref_ptr<SurfaceMesh> run(std::string& failure) {
    const std::size_t rows = std::size_t(ny_) * std::size_t(nz_);
    counts_.resize(rows);
    starts_.resize(rows);
    const int slices = nz_ - 1;
    std::vector<RowCounts> sliceTotals(static_cast<std::size_t>(nz_));
    parallelSlices(slices, [&](int k) { sliceTotals[std::size_t(k)] = countSlice(k); });
    std::fill(counts_.begin() + std::ptrdiff_t(std::size_t(slices) * ny_), counts_.end(),
              RowCounts{});

    // Points on grid edges first, then the centroids; every count as a running sum over slices.
    std::vector<RowStart> sliceStarts(static_cast<std::size_t>(nz_));
    std::uint64_t points = 0, edges = 0, triangles = 0, centroids = 0;
    for (int k = 0; k < nz_; ++k) {
      const RowCounts& c = sliceTotals[std::size_t(k)];
      sliceStarts[std::size_t(k)] = {std::uint32_t(points), std::uint32_t(edges),
                                     std::uint32_t(triangles), std::uint32_t(centroids)};
      points += std::uint64_t(c.px) + c.py + c.pz;
      edges += std::uint64_t(c.fx) + c.fy + c.fz + c.internal;
      triangles += c.triangles;
      centroids += c.centroids;
    }
    auto surface = SurfaceMesh::create();
    if (triangles == 0) return surface;
    if (points + centroids >= (std::uint64_t(1) << 31) || 2 * edges >= (std::uint64_t(1) << 31)) {
      failure = "the surface has more than two billion elements";
      return nullptr;
    }
    if (2 * edges != 3 * triangles) {
      failure = "internal error: marching cubes left a segment on a cube face unmatched";
      return nullptr;
    }
    centroidBase_ = std::uint32_t(points);
    parallelSlices(nz_, [&](int k) { startSlice(k, sliceStarts[std::size_t(k)]); });

    mesh_ = &surface->mesh;
    mesh_->resize(std::size_t(points + centroids), std::size_t(edges), std::size_t(triangles));
    parallelSlices(slices, [&](int k) { emitSlice(k); });

    // Every vertex takes its half-edge from the cube that owns it: one left without is a bug.
    std::atomic<bool> orphan{false};
    const std::size_t vertices = mesh_->n_vertices();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertices, 16384), [&](const auto& range) {
      for (std::size_t v = range.begin(); v != range.end(); ++v) {
        if (!mesh_->halfedge_handle(TriMesh::VertexHandle(int(v))).is_valid()) orphan = true;
      }
    });
    if (orphan) {
      failure = "internal error: a marching cubes vertex belongs to no triangle";
      return nullptr;
    }
    return surface;
  }

 private:
  template <class Body>
  static void parallelSlices(int count, const Body& body) {
    tbb::parallel_for(tbb::blocked_range<int>(0, count, 1), [&](const auto& range) {
      for (int k = range.begin(); k != range.end(); ++k)
        body(k);
    });
  }

  std::size_t row(int j, int k) const { return std::size_t(k) * ny_ + std::size_t(j); }

  // The cubes of row (j, k) that can hold surface, [lo, hi]; false when none can.
  bool span(int j, int k, int& lo, int& hi) const {
    const std::size_t r0 = row(j, k), r1 = row(j, k + 1);
    const auto& f = trims_.first;
    const auto& l = trims_.last;
    hi = std::max(std::max(l[r0], l[r0 + 1]), std::max(l[r1], l[r1 + 1]));
    if (hi < 0) return false;
    lo = std::min(std::min(f[r0], f[r0 + 1]), std::min(f[r1], f[r1 + 1])) - 1;
    return true;
  }

  // Calls cube(i, t, config, v) for every cube of row (j, k) that the surface crosses; t = i - lo
  // indexes the rows read from lo on, v points at the cube's eight values (when there are any).
  template <class Cube>
  void walk(int j, int k, int lo, int hi, const Cube& cube) const {
    const std::uint8_t* a = s_.bits(j, k, lo);
    const std::uint8_t* b = s_.bits(j + 1, k, lo);
    const std::uint8_t* c = s_.bits(j, k + 1, lo);
    const std::uint8_t* d = s_.bits(j + 1, k + 1, lo);
    const auto column = [&](int t) {
      return (a[t] != 0) | ((b[t] != 0) << 1) | ((c[t] != 0) << 2) | ((d[t] != 0) << 3);
    };
    int q0 = column(0);
    for (int t = 0; t <= hi - lo; ++t) {
      const int q1 = column(t + 1);
      const int config = kSpread[q0] | (kSpread[q1] << 1);
      q0 = q1;
      if (config != 0 && config != 255) cube(lo + t, t, config);
    }
  }

  // The cube's values in corner order, where the samples have values.
  void gather(int j, int k, int lo, int t, float* v) const {
    if constexpr (Samples::kValues) {
      const float* rows[4] = {s_.values(j, k, lo), s_.values(j + 1, k, lo), s_.values(j, k + 1, lo),
                              s_.values(j + 1, k + 1, lo)};
      for (int q = 0; q < 4; ++q) {
        v[2 * q] = rows[q][t];
        v[2 * q + 1] = rows[q][t + 1];
      }
    }
  }

  // Exact float comparisons below are deliberate: both cubes that share a face must compute the
  // same sum from the same values in the same order.
  int joinedFaces(int config, const float* v) const {
    const int ambiguous = cases_.ambiguousFaces(config);
    if (ambiguous == 0) return 0;
    if constexpr (!Samples::kValues) {
      return ambiguous & binaryJoined_;
    } else {
      const float sums[6] = {(v[0] + v[2]) + (v[4] + v[6]), (v[1] + v[3]) + (v[5] + v[7]),
                             (v[0] + v[1]) + (v[4] + v[5]), (v[2] + v[3]) + (v[6] + v[7]),
                             (v[0] + v[1]) + (v[2] + v[3]), (v[4] + v[5]) + (v[6] + v[7])};
      int joined = 0;
      for (int f = 0; f < 6; ++f) {
        if (((ambiguous >> f) & 1) && double(sums[f]) > iso4_) joined |= 1 << f;
      }
      return joined;
    }
  }

  RowCounts countSlice(int k) {
    RowCounts slice;
    for (int j = 0; j < ny_; ++j) {
      RowCounts c;
      int lo = 0, hi = -1;
      if (j + 1 < ny_ && span(j, k, lo, hi)) {
        walk(j, k, lo, hi, [&](int, int t, int config) {
          float v[8];
          gather(j, k, lo, t, v);
          const auto& x = cases_.crossings(config);
          c.px += x.edges & 1;
          c.py += (x.edges >> 4) & 1;
          c.pz += (x.edges >> 8) & 1;
          c.fx += x.segments[0];
          c.fy += x.segments[2];
          c.fz += x.segments[4];
          const auto& r = cases_.recipe(config, joinedFaces(config, v));
          c.internal += r.internalEdges;
          c.triangles += r.triangles;
          c.centroids += r.centroids;
        });
      }
      counts_[row(j, k)] = c;
      slice.px += c.px;
      slice.py += c.py;
      slice.pz += c.pz;
      slice.fx += c.fx;
      slice.fy += c.fy;
      slice.fz += c.fz;
      slice.internal += c.internal;
      slice.triangles += c.triangles;
      slice.centroids += c.centroids;
    }
    return slice;
  }

  void startSlice(int k, RowStart at) {
    for (int j = 0; j < ny_; ++j) {
      const RowCounts& c = counts_[row(j, k)];
      starts_[row(j, k)] = at;
      at.point += c.px + c.py + c.pz;
      at.edge += c.fx + c.fy + c.fz + c.internal;
      at.triangle += c.triangles;
      at.centroid += c.centroids;
    }
  }

  // Where the point on cube edge `e` of cube (i, j, k) lies.
  glm::dvec3 edgePoint(int i, int j, int k, int e, int config, const float* v) const {
    const auto [low, high] = MarchingCubesTable::edgeCorners(e);
    double fraction;
    if constexpr (Samples::kValues) {
      fraction = std::clamp((iso_ - v[low]) / (double(v[high]) - double(v[low])), kMinFraction,
                            1.0 - kMinFraction);
    } else {
      fraction = ((config >> low) & 1) ? inFraction_ : outFraction_;
    }
    (void)high;
    // Selected, not indexed: writing one lane of a vector in memory and reading it whole stalls.
    const int axis = e >> 2;
    const glm::dvec3 local(i + (low & 1) + (axis == 0 ? fraction : 0.0),
                           j + ((low >> 1) & 1) + (axis == 1 ? fraction : 0.0),
                           k + (low >> 2) + (axis == 2 ? fraction : 0.0));
    return base_ + axes_ * local;
  }

  void setPoint(std::uint32_t id, const glm::dvec3& p) {
    mesh_->set_point(TriMesh::VertexHandle(int(id)), TriMesh::Point(p.x, p.y, p.z));
  }

  void emitSlice(int k) {
    for (int j = 0; j + 1 < ny_; ++j) {
      int lo = 0, hi = -1;
      if (counts_[row(j, k)].triangles == 0 || !span(j, k, lo, hi)) continue;
      const RowStart& own = starts_[row(j, k)];
      const RowStart& up = starts_[row(j + 1, k)];    // the +y neighbour
      const RowStart& next = starts_[row(j, k + 1)];  // the +z neighbour
      const RowStart& both = starts_[row(j + 1, k + 1)];
      const RowCounts& cOwn = counts_[row(j, k)];
      const RowCounts& cUp = counts_[row(j + 1, k)];
      const RowCounts& cNext = counts_[row(j, k + 1)];
      // Running ids at the current cube: x-edge points of the four grid rows, y-edge points of
      // rows (j, k) and (j, k + 1), z-edge points of rows (j, k) and (j + 1, k), face segments.
      std::uint32_t X[4] = {own.point, up.point, next.point, both.point};
      std::uint32_t Y[2] = {own.point + cOwn.px, next.point + cNext.px};
      std::uint32_t Z[2] = {own.point + cOwn.px + cOwn.py, up.point + cUp.px + cUp.py};
      std::uint32_t FX = own.edge;
      std::uint32_t FY[2] = {own.edge + cOwn.fx, up.edge + cUp.fx};
      std::uint32_t FZ[2] = {own.edge + cOwn.fx + cOwn.fy, next.edge + cNext.fx + cNext.fy};
      std::uint32_t internal = own.edge + cOwn.fx + cOwn.fy + cOwn.fz;
      std::uint32_t triangle = own.triangle;
      std::uint32_t centroid = centroidBase_ + own.centroid;
      walk(j, k, lo, hi, [&](int i, int t, int config) {
        float v[8];
        gather(j, k, lo, t, v);
        const auto& x = cases_.crossings(config);
        const unsigned crossed = x.edges;
        const auto bit = [&](int e) { return std::uint32_t((crossed >> e) & 1); };
        std::uint32_t ids[Cases::kEdges + 4] = {X[0], X[1],
                                                X[2], X[3],
                                                Y[0], Y[0] + bit(4),
                                                Y[1], Y[1] + bit(6),
                                                Z[0], Z[0] + bit(8),
                                                Z[1], Z[1] + bit(10),
                                                0,    0,
                                                0,    0};
        const std::uint32_t faceBase[Cases::kFaces] = {
            FX, FX + x.segments[0], FY[0], FY[1], FZ[0], FZ[1]};
        const auto& recipe = cases_.recipe(config, joinedFaces(config, v));
        for (const int e : {0, 4, 8}) {
          if (bit(e)) setPoint(ids[e], edgePoint(i, j, k, e, config, v));
        }
        if (recipe.centroids) {
          const std::uint8_t* polygon = cases_.centroidPolygons(recipe);
          for (int m = 0; m < recipe.centroids; ++m) {
            const int n = *polygon++;
            glm::dvec3 sum(0.0);
            for (int q = 0; q < n; ++q)
              sum += edgePoint(i, j, k, polygon[q], config, v);
            polygon += n;
            ids[Cases::kCentroid + m] = centroid + std::uint32_t(m);
            setPoint(centroid + std::uint32_t(m), sum / double(n));
          }
        }
        const Cases::Triangle* tris = cases_.triangles(recipe);
        for (int n = 0; n < recipe.triangles; ++n) {
          std::uint8_t corner[3] = {tris[n].corner[0], tris[n].corner[1], tris[n].corner[2]};
          std::uint32_t h[3];
          for (int s = 0; s < 3; ++s) {
            const int code = tris[n].side[s];
            if (code < Cases::kInternal) {
              const int f = code >> 1;
              h[s] = 2 * (faceBase[f] + std::uint32_t(code & 1)) + ((f & 1) ? 0u : 1u);
            } else {
              const int q = code - Cases::kInternal;
              h[s] = 2 * (internal + std::uint32_t(q >> 1)) + std::uint32_t(q & 1);
            }
          }
          if (flip_) {
            // A mirrored grid turns every triangle round, and each half-edge into its opposite.
            std::swap(corner[1], corner[2]);
            const std::uint32_t h0 = h[0];
            h[0] = h[2] ^ 1u;
            h[1] ^= 1u;
            h[2] = h0 ^ 1u;
          }
          const TriMesh::FaceHandle face{int(triangle++)};
          mesh_->set_halfedge_handle(face, TriMesh::HalfedgeHandle(int(h[0])));
          for (int s = 0; s < 3; ++s) {
            const TriMesh::HalfedgeHandle heh{int(h[s])};
            mesh_->set_vertex_handle(heh, TriMesh::VertexHandle(int(ids[corner[(s + 1) % 3]])));
            mesh_->set_face_handle(heh, face);
            mesh_->set_next_halfedge_handle(heh, TriMesh::HalfedgeHandle(int(h[(s + 1) % 3])));
            const int c = corner[s];
            if (c == 0 || c == 4 || c == 8 || c >= Cases::kCentroid) {
              mesh_->set_halfedge_handle(TriMesh::VertexHandle(int(ids[c])), heh);
            }
          }
        }
        for (int r = 0; r < 4; ++r)
          X[r] += bit(r);
        Y[0] += bit(4);
        Y[1] += bit(6);
        Z[0] += bit(8);
        Z[1] += bit(10);
        FX += x.segments[0];
        FY[0] += x.segments[2];
        FY[1] += x.segments[3];
        FZ[0] += x.segments[4];
        FZ[1] += x.segments[5];
        internal += recipe.internalEdges;
        centroid += recipe.centroids;
      });
    }
  }

  const Samples& s_;
  int nx_, ny_, nz_;
  const Trims& trims_;
  const Cases& cases_;
  double iso_, iso4_, inFraction_, outFraction_;
  int binaryJoined_;
  glm::dvec3 base_{0.0};
  glm::dmat3 axes_{1.0};
  bool flip_ = false;
  McBuffer<RowCounts> counts_;
  McBuffer<RowStart> starts_;
  std::uint32_t centroidBase_ = 0;
  TriMesh* mesh_ = nullptr;
};

// Trims of a row of samples: first and last inside index, shifted by `shift`.
template <class T, class Inside>
void trimRow(const T* row, int n, int shift, const Inside& inside, std::int32_t& first,
             std::int32_t& last) {
  int f = 0;
  while (f < n && !inside(row[f]))
    ++f;
  if (f == n) return;
  int l = n - 1;
  while (!inside(row[l]))
    --l;
  first = f + shift;
  last = l + shift;
}

void resetTrims(Trims& trims, std::size_t rows, int nx) {
  trims.first.assign(rows, nx);
  trims.last.assign(rows, -1);
}

}  // namespace

namespace {

// Flying edges straight over mask voxels of `dims`, voxel (0, 0, 0) at index `lo` of `geometry`.
sg::ref_ptr<SurfaceMesh> extractVoxels(const std::uint8_t* voxels, const glm::ivec3& dims,
                                       const VolumeGeometry& geometry, const glm::ivec3& lo,
                                       double iso, std::string& failure) {
  const glm::ivec3 padded = dims + 2;
  Trims trims;
  resetTrims(trims, std::size_t(padded.y) * std::size_t(padded.z), padded.x);
  std::atomic<bool> touchesX{false};
  tbb::parallel_for(tbb::blocked_range<int>(0, dims.z, 1), [&](const auto& range) {
    for (int k = range.begin(); k != range.end(); ++k) {
      for (int j = 0; j < dims.y; ++j) {
        const std::uint8_t* row = voxels + (std::size_t(k) * dims.y + std::size_t(j)) * dims.x;
        // Most rows are empty: an OR over the whole row, which the compiler vectorises, finds
        // them without a branch per voxel.
        std::uint8_t any = 0;
        for (int i = 0; i < dims.x; ++i)
          any |= row[i];
        if (any == 0) continue;
        const std::size_t r = std::size_t(k + 1) * padded.y + std::size_t(j + 1);
        trimRow(
            row, dims.x, 1, [](std::uint8_t v) { return v != 0; }, trims.first[r], trims.last[r]);
        if (trims.first[r] == 1 || trims.last[r] == dims.x) touchesX = true;
      }
    }
  });
  if (touchesX) {
    // The rows are read one voxel past their ends: give them room in a copy padded along x.
    const glm::ivec3 wider(dims.x + 2, dims.y, dims.z);
    std::vector<std::uint8_t> copy(std::size_t(wider.x) * wider.y * wider.z, 0);
    for (std::size_t r = 0; r < std::size_t(dims.y) * dims.z; ++r)
      std::copy_n(voxels + r * dims.x, dims.x, copy.data() + r * wider.x + 1);
    return extractVoxels(copy.data(), wider, geometry, lo - glm::ivec3(1, 0, 0), iso, failure);
  }
  const std::vector<std::uint8_t> zeros(std::size_t(padded.x) + 1, 0);
  const MaskSamples samples{voxels, dims, zeros.data()};
  Extractor<MaskSamples> extractor(samples, padded, trims, geometry, lo, iso);
  return extractor.run(failure);
}

}  // namespace

sg::ref_ptr<SurfaceMesh> FlyingEdges::extractMask(const LabelVolume& mask, double iso,
                                                  std::string& failure) {
  return extractVoxels(mask.voxels.data(), mask.geometry.dims, mask.geometry, glm::ivec3(0), iso,
                       failure);
}

sg::ref_ptr<SurfaceMesh> FlyingEdges::extractField(const VolumeGeometry& geometry, double iso,
                                                   const glm::ivec3& lo, const glm::ivec3& size,
                                                   const SourceFactory& sources,
                                                   std::string& failure) {
  const glm::ivec3 padded = size + 2;
  const std::size_t sliceSize = std::size_t(padded.x) * std::size_t(padded.y);
  const std::size_t count = sliceSize * std::size_t(padded.z);
  McBuffer<float> values(count, 0.0f);
  McBuffer<std::uint8_t> inside(count, 0);
  Trims trims;
  resetTrims(trims, std::size_t(padded.y) * std::size_t(padded.z), padded.x);
  // Runs of slices, each with a source of its own (a streaming blur must start somewhere).
  const int runs = std::clamp(size.z / 16, 1, 4);
  const float level = static_cast<float>(iso);
  tbb::parallel_for(tbb::blocked_range<int>(0, runs, 1), [&](const auto& range) {
    for (int run = range.begin(); run != range.end(); ++run) {
      const int kBegin = size.z * run / runs, kEnd = size.z * (run + 1) / runs;
      SliceSource source = sources();
      for (int k = kBegin; k < kEnd; ++k) {
        float* slice = values.data() + std::size_t(k + 1) * sliceSize;
        source(k, slice + padded.x + 1, padded.x);
        std::uint8_t* flags = inside.data() + std::size_t(k + 1) * sliceSize;
        for (int j = 1; j <= size.y; ++j) {
          const float* row = slice + std::size_t(j) * padded.x;
          std::uint8_t* out = flags + std::size_t(j) * padded.x;
          for (int i = 1; i <= size.x; ++i)
            out[i] = row[i] > level ? 1 : 0;
          const std::size_t r = std::size_t(k + 1) * padded.y + std::size_t(j);
          trimRow(
              out + 1, size.x, 1, [](std::uint8_t v) { return v != 0; }, trims.first[r],
              trims.last[r]);
        }
      }
    }
  });
  const BoxSamples samples{inside.data(), values.data(), padded.x, padded.y};
  Extractor<BoxSamples> extractor(samples, padded, trims, geometry, lo, iso);
  return extractor.run(failure);
}

}  // namespace hes::pipeline
