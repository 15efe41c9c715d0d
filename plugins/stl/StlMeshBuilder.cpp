#include "StlMeshBuilder.h"

#include <bit>
#include <cmath>

namespace hes::stl {

glm::vec3 triangleNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  // In double: long thin triangles of a fine scan lose the normal's direction in float.
  const glm::dvec3 n = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
  const double length = glm::length(n);
  if (!(length > 0.0) || !std::isfinite(length)) return glm::vec3(0.0f);
  return glm::vec3(n / length);
}

std::size_t StlMeshBuilder::PositionHash::operator()(const PositionKey& k) const {
  std::uint64_t h = k.x;
  h = h * 0x9E3779B97F4A7C15ull ^ k.y;
  h = h * 0x9E3779B97F4A7C15ull ^ k.z;
  return std::size_t(h ^ (h >> 29));
}

StlMeshBuilder::PositionKey StlMeshBuilder::keyOf(const glm::vec3& p) {
  // +0 and -0 are the same position; adding 0.0f turns -0 into +0.
  return PositionKey{std::bit_cast<std::uint32_t>(p.x + 0.0f),
                     std::bit_cast<std::uint32_t>(p.y + 0.0f),
                     std::bit_cast<std::uint32_t>(p.z + 0.0f)};
}

void StlMeshBuilder::beginSolid(std::string name) {
  current_ = sg::Geometry::create();
  current_->name = std::move(name);
  indices_.clear();
  welded_.clear();
  facets_ = 0;
}

std::uint32_t StlMeshBuilder::weldedIndex(const glm::vec3& p) {
  auto [it, inserted] = welded_.try_emplace(keyOf(p), std::uint32_t(current_->vertices.size()));
  if (inserted) {
    current_->vertices.push_back(p);
    current_->normals.emplace_back(0.0f);
  }
  return it->second;
}

void StlMeshBuilder::addFacet(const glm::vec3& normal, const glm::vec3& a, const glm::vec3& b,
                              const glm::vec3& c) {
  if (!current_) beginSolid({});
  ++facets_;
  if (weld_) {
    // Unnormalised cross product: its length is twice the area, which weights the average.
    const glm::vec3 areaNormal = glm::cross(b - a, c - a);
    for (const glm::vec3* p : {&a, &b, &c}) {
      const std::uint32_t i = weldedIndex(*p);
      current_->normals[i] += areaNormal;
      indices_.push_back(i);
    }
    return;
  }
  glm::vec3 n = normal;
  const bool usable = std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z) &&
                      (n.x != 0.0f || n.y != 0.0f || n.z != 0.0f);
  if (!usable) n = triangleNormal(a, b, c);
  current_->vertices.insert(current_->vertices.end(), {a, b, c});
  current_->normals.insert(current_->normals.end(), {n, n, n});
}

void StlMeshBuilder::endSolid() {
  if (!current_) return;
  sg::Geometry& g = *current_;
  g.normalBinding = sg::Binding::PerVertex;
  if (weld_) {
    for (glm::vec3& n : g.normals) {
      const float length = glm::length(n);
      n = length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0.0f);
    }
    if (!indices_.empty())
      g.primitives.push_back(
          sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, std::move(indices_)));
  } else if (!g.vertices.empty()) {
    g.primitives.push_back(sg::PrimitiveSet::arrays(sg::PrimitiveMode::Triangles, 0,
                                                    std::uint32_t(g.vertices.size())));
  }
  g.dirty();
  // An empty solid draws nothing; an empty geometry would only trouble later stages.
  if (!g.vertices.empty()) root_->addChild(current_);
  current_ = nullptr;
  indices_.clear();
  welded_.clear();
}

sg::ref_ptr<sg::Group> StlMeshBuilder::finish() {
  endSolid();
  return root_;
}

}  // namespace hes::stl
