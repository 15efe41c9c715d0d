#include "CreaseSplitter.h"

#include <cmath>

#include "OsgVectorMath.h"
#include "sg/nodes/Geometry.h"

namespace sg {

namespace {

// OSG keeps the angle as a float and takes cos(angle * 0.5) in double, stored as a float again.
float maxDeviationDot(double creaseAngle) {
  const float angle = static_cast<float>(creaseAngle);
  return static_cast<float>(std::cos(static_cast<double>(angle) * 0.5));
}

constexpr std::uint32_t kNotProblem = UINT32_MAX;

}  // namespace

CreaseSplitter::CreaseSplitter(Geometry& geometry, double creaseAngle)
    : geometry_(geometry), maxDeviationDot_(maxDeviationDot(creaseAngle)) {}

void CreaseSplitter::run() {
  geometry_.normals.assign(geometry_.vertices.size(), glm::vec3(0.0f));
  geometry_.normalBinding = Binding::PerVertex;
  collectTriangles();
  accumulateNormals();
  findProblemVertices();
  splitProblemVertices();
  rebuildPrimitiveSets();
  accumulateNormals();
}

void CreaseSplitter::collectTriangles() {
  const std::size_t n = geometry_.vertices.size();
  std::size_t expected = 0;
  for (const auto& set : geometry_.primitives)
    expected += triangleCount(set);
  triangles_.reserve(expected);
  faceNormals_.reserve(expected);
  for (std::uint32_t s = 0; s < geometry_.primitives.size(); ++s)
    forEachTriangle(geometry_.primitives[s],
                    [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
                      if (a == b || b == c || a == c) return;
                      if (a >= n || b >= n || c >= n)
                        return;  // invalid geometry: ignored, never read
                      glm::vec3 normal = osgmath::faceCross(
                          geometry_.vertices[a], geometry_.vertices[b], geometry_.vertices[c]);
                      osgmath::normalize(normal);
                      triangles_.push_back({s, {a, b, c}});
                      faceNormals_.push_back(normal);
                    });
}

void CreaseSplitter::accumulateNormals() {
  auto& normals = geometry_.normals;
  normals.assign(geometry_.vertices.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (std::uint32_t corner : triangles_[t].corners)
      normals[corner] += faceNormals_[t];
  for (auto& normal : normals)
    osgmath::normalize(normal);
}

void CreaseSplitter::findProblemVertices() {
  const auto& normals = geometry_.normals;
  std::vector<std::uint32_t> problemOf(geometry_.vertices.size(), kNotProblem);
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (std::uint32_t corner : triangles_[t].corners)
      if (problemOf[corner] == kNotProblem &&
          osgmath::dot(faceNormals_[t], normals[corner]) < maxDeviationDot_) {
        problemOf[corner] = static_cast<std::uint32_t>(problemVertices_.size());
        problemVertices_.push_back(corner);
      }

  // The triangles around each problem vertex, in the order the triangles were met.
  problemOffsets_.assign(problemVertices_.size() + 1, 0);
  for (const auto& triangle : triangles_)
    for (std::uint32_t corner : triangle.corners)
      if (problemOf[corner] != kNotProblem) ++problemOffsets_[problemOf[corner] + 1];
  for (std::size_t i = 1; i < problemOffsets_.size(); ++i)
    problemOffsets_[i] += problemOffsets_[i - 1];
  problemTriangles_.resize(problemOffsets_.back());
  std::vector<std::uint32_t> fill(problemOffsets_.begin(), problemOffsets_.end() - 1);
  for (std::uint32_t t = 0; t < triangles_.size(); ++t)
    for (std::uint32_t corner : triangles_[t].corners)
      if (problemOf[corner] != kNotProblem) problemTriangles_[fill[problemOf[corner]]++] = t;
}

void CreaseSplitter::splitProblemVertices() {
  std::vector<std::uint32_t> around;
  for (std::size_t i = 0; i < problemVertices_.size(); ++i) {
    around.assign(problemTriangles_.begin() + problemOffsets_[i],
                  problemTriangles_.begin() + problemOffsets_[i + 1]);
    if (around.size() > 1) splitVertex(problemVertices_[i], around);
  }
}

void CreaseSplitter::splitVertex(std::uint32_t vertex, std::vector<std::uint32_t>& around) {
  if (around.size() == 2) {
    moveCorner(around[1], vertex, duplicateVertex(vertex));
    return;
  }
  // Greedy grouping around the first remaining triangle; what is not taken keeps its order.
  // Costs triangles x groups per vertex, small for any real mesh.
  std::vector<std::uint32_t> group;
  while (!around.empty()) {
    const glm::vec3 seed = faceNormals_[around.front()];
    group.assign(1, around.front());
    std::size_t kept = 0;
    for (std::size_t j = 1; j < around.size(); ++j) {
      if (osgmath::dot(seed, faceNormals_[around[j]]) >= maxDeviationDot_)
        group.push_back(around[j]);
      else
        around[kept++] = around[j];
    }
    around.resize(kept);
    const std::uint32_t copy = duplicateVertex(vertex);
    for (std::uint32_t t : group)
      moveCorner(t, vertex, copy);
  }
}

void CreaseSplitter::moveCorner(std::uint32_t triangle, std::uint32_t from, std::uint32_t to) {
  for (std::uint32_t& corner : triangles_[triangle].corners)
    if (corner == from) corner = to;
}

std::uint32_t CreaseSplitter::duplicateVertex(std::uint32_t vertex) {
  Geometry& g = geometry_;
  const std::size_t n = g.vertices.size();
  // Every array that runs per vertex gets the copy, as OSG's DuplicateVertex does.
  if (g.colorBinding == Binding::PerVertex && g.colors.size() == n)
    g.colors.push_back(g.colors[vertex]);
  if (g.tangents.size() == n) g.tangents.push_back(g.tangents[vertex]);
  for (auto& unit : g.texCoords)
    if (unit.size() == n) unit.push_back(unit[vertex]);
  g.normals.push_back(g.normals[vertex]);
  g.vertices.push_back(g.vertices[vertex]);
  return static_cast<std::uint32_t>(n);
}

void CreaseSplitter::rebuildPrimitiveSets() {
  for (std::size_t begin = 0; begin < triangles_.size();) {
    const std::uint32_t set = triangles_[begin].set;
    std::size_t end = begin;
    while (end < triangles_.size() && triangles_[end].set == set)
      ++end;
    std::vector<std::uint32_t> indices;
    indices.reserve((end - begin) * 3);
    for (std::size_t t = begin; t < end; ++t)
      indices.insert(indices.end(), triangles_[t].corners.begin(), triangles_[t].corners.end());
    geometry_.primitives[set] =
        PrimitiveSet::elements(PrimitiveMode::Triangles, std::move(indices));
    begin = end;
  }
}

}  // namespace sg
