// Timings and texture figures of both uv methods on noisy icospheres (and, where the shared
// data and OpenMesh's Decimater are there, on the CHAOS liver); key: value lines, run by hand.
#include <cstdio>
#include <string>

#include "IcoSphere.h"
#include "LiverMeshes.h"
#include "TextureCoordinates.h"
#include "UvMetrics.h"

namespace hp = hes::pipeline;

namespace {

void report(const char* name, const hp::TriMesh& hpm, const hp::TriMesh& lpm) {
  for (int variant = 0; variant < 3; ++variant) {
    auto method = variant == 2 ? hp::UvMethod::Paper : hp::UvMethod::Rays;
    hp::TriMesh mesh = hpm;
    hp::UvOptions options;
    options.method = method;
    options.unfoldCorners = variant == 0;
    auto computed = hp::computeTextureCoordinates(mesh, lpm, options);
    const char* m = variant == 0 ? "rays" : (variant == 1 ? "rays_projected" : "paper");
    if (auto* error = std::get_if<sg::Diagnostic>(&computed)) {
      std::printf("%s.%s.error: %s\n", name, m, error->format().c_str());
      continue;
    }
    const auto& r = std::get<hp::UvReport>(computed);
    auto metrics = hp::measureUv(mesh);
    std::printf("%s.%s.hpm_triangles: %zu\n", name, m, mesh.n_faces());
    std::printf("%s.%s.lpm_triangles: %zu\n", name, m, lpm.n_faces());
    std::printf("%s.%s.ms: %.2f\n", name, m, r.ms);
    std::printf("%s.%s.offset_mm: %.4f\n", name, m, r.offsetMm);
    std::printf("%s.%s.mean_distance_mm: %.4f\n", name, m, r.meanDistanceMm);
    std::printf("%s.%s.degenerate: %zu\n", name, m, metrics.degenerate);
    std::printf("%s.%s.stretch_p50: %.3f\n", name, m, metrics.stretchMedian);
    std::printf("%s.%s.stretch_p95: %.3f\n", name, m, metrics.stretchP95);
    std::printf("%s.%s.stretch_max: %.3g\n", name, m, metrics.stretchMax);
    std::printf("%s.%s.seams: %zu\n", name, m, metrics.seamDiscontinuities);
    std::printf("%s.%s.seam_mismatch_max: %.5f\n", name, m, metrics.seamMismatchMax);
    std::printf("%s.%s.split_edges: %zu\n", name, m, metrics.splitEdges);
    std::printf("%s.%s.lpm_edge_crossings: %zu\n", name, m, r.lpmEdgeCrossings);
    std::printf("%s.%s.outside_hits: %zu\n", name, m, r.outsideHits);
    std::printf("%s.%s.widened: %zu\n", name, m, r.widenedSearches);
    std::printf("%s.%s.projected_corners: %zu\n", name, m, r.projectedCorners);
    std::printf("%s.%s.split_vertices: %zu\n", name, m, r.splitVertices);
  }
}

}  // namespace

int main() {
  auto turn = hes_test::rotation({0.3, 1.0, 0.2}, 0.7);
  auto hpm = hes_test::icoSphere(5, 60.0, 0.01, 7);
  report("sphere_20480_320", hpm, hes_test::icoSphere(2, 61.0, 0.0, 1, turn));
  report("sphere_20480_1280", hpm, hes_test::icoSphere(3, 60.5, 0.0, 1, turn));
  report("sphere_20480_5120", hpm, hes_test::icoSphere(4, 60.2, 0.0, 1, turn));
  // As fine as the HPM: the paper's scan of every coarse vertex per fine vertex grows with it,
  // the rays' search does not.
  report("sphere_20480_20480", hpm, hes_test::icoSphere(5, 60.1, 0.0, 1, turn));
  auto liver = hes_test::liverMeshes(std::string(HES_BENCH_SHARED_DATA) +
                                     "/chaos-mr-t2spir-1/liver_mask.mha");
  if (liver) {
    std::size_t cones = 0;
    for (auto v : liver->second.vertices())
      cones += liver->second.valence(v) != 6;
    std::printf("chaos_liver.lpm_cone_vertices: %zu\n", cones);
    report("chaos_liver", liver->first, liver->second);
  } else {
    std::printf("chaos_liver: skipped (no mask)\n");
  }
  return 0;
}
