#pragma once

#include <cstdint>
#include <functional>
#include <variant>
#include <vector>

#include "pipeline/mesh/SurfaceMesh.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

enum class UvMethod {
  // Each fine triangle takes one coarse triangle (the one a ray from its centroid hits, found
  // through a grid of coarse triangles) and all three corners from it: seamless by construction.
  Rays,
  // The paper's section 3.3, for comparison: per fine vertex, the closest coarse vertex by a scan
  // of every coarse vertex, rays against the triangles around it, one UV per vertex.
  Paper,
};

struct UvOptions {
  UvMethod method = UvMethod::Rays;
  // How far above the coarse triangle (along its normal) rays start, mm; 0 picks three times the
  // mean fine-to-coarse distance. A point deeper than this below every triangle widens the search.
  double offsetMm = 0.0;
  // Rays: a corner takes the texel its own ray finds (on the coarse triangle under the vertex),
  // carried into the face's coarse triangle's tile by the tiling's symmetry (TileFrames.h): the
  // two sides of every fine edge then show the same texture. False: every corner is projected
  // onto the face's coarse triangle's plane (the literal construction; across a coarse edge the
  // sides then differ by about the fine mesh's height over the coarse one times the fold angle).
  bool unfoldCorners = true;
  // Asked every few thousand vertices or faces; true stops with an error, `hpm` as it was. May
  // be empty.
  std::function<bool()> cancelled;
};

struct UvReport {
  double offsetMm = 0.0;        // the offset used
  double meanDistanceMm = 0.0;  // mean distance of (sampled) fine vertices to the coarse mesh
  // Fine edges whose two sides took different coarse triangles (Paper: whose two endpoints did).
  std::size_t lpmEdgeCrossings = 0;
  std::size_t widenedSearches = 0;  // rays that needed a larger search radius than the first
  // Rays whose chosen coarse triangle does not contain the hit (the point lies past every
  // candidate: a fold of the coarse mesh); its negative barycentrics are used.
  std::size_t outsideHits = 0;
  // Fine vertices whose corners carry different UVs (they lie on a coarse edge's band).
  std::size_t splitVertices = 0;
  // Rays with unfoldCorners: corners whose vertex lies over a coarse triangle too far from the
  // face's to relate their tiles (they share no vertex), projected onto the face's plane instead.
  std::size_t projectedCorners = 0;
  // Fine faces that stood nearly on edge to their coarse triangle and would have shown a smear
  // of one colour: each was laid flat into the coarse plane on its own (its edges become seams).
  std::size_t flattenedFaces = 0;
  // Per fine face, the coarse triangle its corners came from; -1 where they came from several.
  std::vector<std::int32_t> faceTriangle;
  double ms = 0.0;
};

// Texture coordinates for the fine mesh `hpm` from the coarse `lpm` (a decimation of the same
// closed surface): every coarse triangle shows the tile of TextureTile.h with corner k of its
// half-edge order at TextureTile::kCornersUv[k]. Writes halfedge texture coordinates (the UV of
// the corner a halfedge points to, in its face) and vertex texture coordinates (one of its
// corners' UVs; they all agree unless the vertex is counted in splitVertices). Meshes without
// faces, non-finite points, or a coarse mesh that does not lie near the fine one give a
// Diagnostic and leave `hpm` as it was.
std::variant<UvReport, sg::Diagnostic> computeTextureCoordinates(TriMesh& hpm, const TriMesh& lpm,
                                                                 const UvOptions& options);

}  // namespace hes::pipeline
