// Micro benchmark of sg::smooth on the real liver surface (50k triangles), at crease angle pi
// (welded by position, as osgconv --smooth) and pi/2 (split at sharp edges, as OSG's PLY reader).
// The mesh is read through the Registry's STL plugin, as hes-conv reads it.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <numbers>

#include "sg/io/Registry.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/visitors/SmoothingVisitor.h"

#ifndef HES_BENCH_MESH
#define HES_BENCH_MESH "LiverSurface.stl"
#endif

namespace {

class FirstGeometry : public sg::Visitor {
 public:
  FirstGeometry() : sg::Visitor(sg::TraversalMode::AllChildren) {}
  using sg::Visitor::apply;
  void apply(sg::Group& group) override {
    if (!found) traverse(group);
  }
  void apply(sg::Geometry& geometry) override {
    if (!found) found = sg::ref_ptr<sg::Geometry>(&geometry);
  }
  sg::ref_ptr<sg::Geometry> found;
};

// Read once for all benchmarks; null (and a message) when the mesh or the STL plugin is missing.
const sg::Geometry* liver() {
  static const sg::ref_ptr<sg::Geometry> geometry = [] {
    const char* env = std::getenv("HES_BENCH_MESH");
    const std::string file = env && *env ? env : HES_BENCH_MESH;
    sg::Registry registry;
    sg::NodeResult read = registry.readNode(file);
    if (!read.ok()) {
      std::cerr << "sg_bench: cannot read " << read.message() << '\n';
      return sg::ref_ptr<sg::Geometry>();
    }
    FirstGeometry finder;
    read.object()->accept(finder);
    if (!finder.found) std::cerr << "sg_bench: " << file << " holds no geometry\n";
    return finder.found;
  }();
  return geometry.get();
}

void smoothLiver(benchmark::State& state, double creaseAngle) {
  const sg::Geometry* source = liver();
  if (!source) {
    state.SkipWithError("no liver geometry (see the message above)");
    return;
  }
  std::size_t vertices = 0;
  for (auto _ : state) {
    // Each round smooths a fresh copy: splitting at pi/2 changes the arrays it works on.
    state.PauseTiming();
    sg::ref_ptr<sg::Geometry> geometry = sg::Geometry::create(*source);
    state.ResumeTiming();
    sg::smooth(*geometry, creaseAngle);
    benchmark::DoNotOptimize(geometry->normals.data());
    vertices = geometry->vertices.size();
  }
  state.counters["triangles"] = double(source->triangleCount());
  state.counters["vertices_in"] = double(source->vertices.size());
  state.counters["vertices_out"] = double(vertices);
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(source->triangleCount()));
}

BENCHMARK_CAPTURE(smoothLiver, crease_pi, std::numbers::pi)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(smoothLiver, crease_half_pi, std::numbers::pi / 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
