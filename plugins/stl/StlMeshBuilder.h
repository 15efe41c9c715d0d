#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "sg/core/ref_ptr.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"

namespace hes::stl {

// Collects facets, one solid at a time, into the scene OpenSceneGraph 3.6.5 makes of an STL
// file: a Group with one Geometry per solid (osgconv writes a Geode per solid, named after it),
// three vertices per facet and the facet normal bound per vertex. osgconv draws them with an
// identity index list; a DrawArrays set draws the same triangles without the indices. Unlike
// OpenSceneGraph, a zero or non-finite normal in the file is replaced by the triangle's own, so
// lighting works on files from exporters that leave the normal out.
//
// With welding, corners at exactly the same position become one vertex (an indexed mesh, as the
// pipeline wants it) with an area-weighted average normal, as SmoothingVisitor at crease angle pi.
class StlMeshBuilder {
 public:
  explicit StlMeshBuilder(bool weld) : weld_(weld), root_(sg::Group::create()) {}

  void beginSolid(std::string name);
  void addFacet(const glm::vec3& normal, const glm::vec3& a, const glm::vec3& b,
                const glm::vec3& c);
  void endSolid();
  std::uint64_t facetsInSolid() const { return facets_; }

  sg::ref_ptr<sg::Group> finish();

 private:
  struct PositionKey {
    std::uint32_t x, y, z;
    bool operator==(const PositionKey&) const = default;
  };
  struct PositionHash {
    std::size_t operator()(const PositionKey& k) const;
  };
  static PositionKey keyOf(const glm::vec3& p);
  std::uint32_t weldedIndex(const glm::vec3& p);

  bool weld_;
  sg::ref_ptr<sg::Group> root_;
  sg::ref_ptr<sg::Geometry> current_;
  std::vector<std::uint32_t> indices_;
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> welded_;
  std::uint64_t facets_ = 0;
};

// The unit normal of a triangle by its winding, or zero for a degenerate one.
glm::vec3 triangleNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

}  // namespace hes::stl
