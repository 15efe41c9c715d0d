#include "MarchingCubes.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <algorithm>
#include <optional>

#include "MarchingCubesSlab.h"

namespace hes::pipeline {

namespace {

constexpr std::uint32_t kNone = MarchingCubesSlab::kNone;
// Slabs by the box's depth alone, so that every machine numbers the mesh alike: two for a liver
// on an MR grid, four for one on a CT grid; thinner slabs spend more on seams than they win.
int slabsFor(int layers) {
  return layers >= 64 ? 4 : layers >= 16 ? 2 : 1;
}

// Ties slab s to the slab before (`prev`, whose output has moved to out.slabs[s - 1]): numbers its
// vertices (those on the shared plane are the slab before's) and pairs the half-edges on the shared
// plane's cube faces, as new edges from `seamEdges` on. False with `failure` set when the two slabs
// disagree (a bug).
bool joinSeam(SlabbedTriangles& out, std::size_t s, MarchingCubesSlab& prev,
              const MarchingCubesSlab& slab, std::uint32_t& seamEdges) {
  IndexedTriangles& own = out.slabs[s];
  const std::size_t n = own.points.size();
  std::vector<std::uint32_t>& ids = out.vertexIds[s];
  ids.assign(n, kNone);
  // The seam's vertices were all made in the slab's first layer, so their ids are small.
  std::vector<std::uint32_t> prevLocal;
  for (const auto& v : slab.seamVertices()) {
    const std::uint32_t p = prev.lastPlaneVertex(v.alongY, v.at);
    if (p == kNone) {
      out.failure = "internal error: marching cubes slabs disagree on a vertex of their seam";
      return false;
    }
    if (prevLocal.size() <= v.id) prevLocal.resize(v.id + 1, kNone);
    prevLocal[v.id] = p;
    ids[v.id] = out.vertexId(s - 1, p);
  }
  std::uint32_t next = out.vertexOffset[s];
  for (std::uint32_t& id : ids) {
    if (id == kNone) id = next++;
  }
  for (const auto& h : slab.seamHalfedges()) {
    const std::uint32_t to = h.to < prevLocal.size() ? prevLocal[h.to] : kNone;
    const std::uint32_t partner = to == kNone ? kNone : prev.takeLastLayerHalfedge(h.column, to);
    if (partner == kNone) {
      out.failure = "internal error: marching cubes slabs disagree on an edge of their seam";
      return false;
    }
    const std::uint32_t e = seamEdges++;
    out.slabs[s - 1].halfedgeIds[partner] = 2 * e - out.halfedgeIdOffset[s - 1];
    own.halfedgeIds[h.halfedge] = 2 * e + 1 - out.halfedgeIdOffset[s];
  }
  return true;
}

// Where the slabs begin and end: equal shares of the expected work, a layer costing something
// of its own and the work of the two slices it lies between.
std::vector<int> splitLayers(int layers, int count, const std::vector<std::uint32_t>& sliceWork) {
  const auto work = [&](int slice) {
    return slice >= 0 && slice < int(sliceWork.size()) ? double(sliceWork[slice]) : 0.0;
  };
  std::vector<double> before(std::size_t(layers) + 1, 0.0);
  for (int z = 0; z < layers; ++z)
    before[z + 1] = before[z] + 1.0 + work(z - 1) + work(z);  // padded slice z is box slice z - 1
  std::vector<int> bounds(std::size_t(count) + 1, layers);
  bounds[0] = 0;
  for (int s = 1; s < count; ++s) {
    const double share = before[layers] * s / count;
    int z = bounds[s - 1] + 1;
    while (z < layers - (count - s) && before[z] < share)
      ++z;
    bounds[s] = z;
  }
  return bounds;
}

}  // namespace

MarchingCubes::MarchingCubes(const VolumeGeometry& geometry, double isoValue)
    : geometry_(geometry), iso_(isoValue) {}

void MarchingCubes::forEachSlab(std::size_t slabs, const std::function<void(std::size_t)>& body) {
  // TBB's threads stay up between calls: starting threads of our own costs about 0.1 ms each on
  // the 2-core VM, a tenth of a small liver's whole extraction.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, slabs, 1), [&](const auto& range) {
    for (std::size_t s = range.begin(); s != range.end(); ++s)
      body(s);
  });
}

IndexedTriangles MarchingCubes::extract(const glm::ivec3& lo, const glm::ivec3& size,
                                        const SliceSource& source) const {
  return extractSlabs(
             lo, size, [&] { return source; }, 1)
      .merge();
}

SlabbedTriangles MarchingCubes::extractSlabs(const glm::ivec3& lo, const glm::ivec3& size,
                                             const SourceFactory& sources, int slabs,
                                             const std::vector<std::uint32_t>& sliceWork) const {
  // The padded box has size + 2 sample slices, so size + 1 layers of cubes.
  const int layers = size.z + 1;
  const int count = std::clamp(slabs > 0 ? slabs : slabsFor(layers), 1, layers);
  const std::vector<int> bounds = splitLayers(layers, count, sliceWork);
  std::vector<std::optional<MarchingCubesSlab>> runs(count);
  std::vector<MarchingCubes::SliceSource> perSlab(count);
  for (auto& s : perSlab)
    s = sources();
  forEachSlab(std::size_t(count), [&](std::size_t s) {
    runs[s].emplace(geometry_, iso_, lo, size, std::move(perSlab[s]), bounds[s], bounds[s + 1]);
    runs[s]->run();
  });

  SlabbedTriangles out;
  out.vertexIds.resize(count);
  std::uint32_t ownEdges = 0;
  for (int s = 0; s < count; ++s) {
    IndexedTriangles& slab = runs[s]->output();
    if (!slab.pairingFailure.empty() && out.failure.empty()) out.failure = slab.pairingFailure;
    out.vertexOffset.push_back(std::uint32_t(out.vertexCount));
    out.triangleOffset.push_back(std::uint32_t(out.triangleCount));
    out.halfedgeIdOffset.push_back(2 * ownEdges);
    out.vertexCount += slab.points.size() - runs[s]->seamVertices().size();
    out.triangleCount += slab.triangles.size();
    ownEdges += slab.edgeCount;
  }
  out.slabs.resize(count);
  out.slabs[0] = std::move(runs[0]->output());
  std::uint32_t edges = ownEdges;
  for (int s = 1; s < count && out.failure.empty(); ++s) {
    out.slabs[s] = std::move(runs[s]->output());
    // The slab before gave its output away but still holds its last plane and layer.
    if (!joinSeam(out, std::size_t(s), *runs[s - 1], *runs[s], edges)) break;
  }
  out.edgeCount = edges;
  if (out.failure.empty() && 2 * std::size_t(edges) != 3 * out.triangleCount) {
    out.failure = "internal error: marching cubes left a segment on a cube face unmatched";
  }
  return out;
}

IndexedTriangles SlabbedTriangles::merge() const {
  IndexedTriangles all;
  all.pairingFailure = failure;
  all.edgeCount = edgeCount;
  all.points.reserve(vertexCount);
  all.triangles.reserve(triangleCount);
  all.halfedgeIds.reserve(3 * triangleCount);
  for (std::size_t s = 0; s < slabs.size(); ++s) {
    const IndexedTriangles& slab = slabs[s];
    for (std::uint32_t v = 0; v < slab.points.size(); ++v) {
      if (vertexId(s, v) < vertexOffset[s]) continue;  // the slab before's
      all.points.push_back(slab.points[v]);
    }
    for (const auto& t : slab.triangles)
      all.triangles.push_back({vertexId(s, t[0]), vertexId(s, t[1]), vertexId(s, t[2])});
    for (const std::uint32_t h : slab.halfedgeIds)
      all.halfedgeIds.push_back(h == kNone ? kNone : h + halfedgeIdOffset[s]);
  }
  return all;
}

}  // namespace hes::pipeline
