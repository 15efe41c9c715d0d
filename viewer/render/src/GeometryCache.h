#pragma once

#include <epoxy/gl.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "sg/core/ref_ptr.h"
#include "sg/nodes/Geometry.h"

namespace hes::render {

struct DrawCommand {
  GLenum mode = GL_TRIANGLES;
  bool indexed = false;
  GLint first = 0;
  GLsizei count = 0;
  std::uintptr_t byteOffset = 0;  // into the index buffer
};

// The GL side of one geometry: a VAO over one vertex buffer (each attribute a packed run) and
// one index buffer holding every indexed primitive set.
struct GlGeometry {
  sg::ref_ptr<const sg::Geometry> geometry;  // held so that its address cannot be reused
  std::uint64_t revision = 0;
  std::uint64_t lastFrame = 0;
  GLuint vao = 0;
  GLuint vertexBuffer = 0;
  GLuint indexBuffer = 0;
  std::vector<DrawCommand> draws;
  unsigned attributeMask = 0;  // bit per AttributeLocation with an array
  glm::vec4 constantColor{1.0f};
  glm::vec3 constantNormal{0.0f, 0.0f, 1.0f};
  std::uint64_t triangles = 0;
  GLsizei vertexCount = 0;
  // Every draw an indexed triangle list, one after the other from the index buffer's start:
  // triangle t of the geometry is indices 3t..3t+2, which deferred shading relies on.
  bool triangleList = false;
  bool drawable = false;  // false when the arrays are inconsistent (not drawn)
};

// GL objects per geometry, uploaded on first sight and again whenever the revision moves on.
// An entry goes when the cache holds the last reference (the geometry left the scene and was
// dropped) or when it was not drawn for `maxIdleFrames` frames.
class GeometryCache {
 public:
  GeometryCache() = default;
  ~GeometryCache();
  GeometryCache(const GeometryCache&) = delete;
  GeometryCache& operator=(const GeometryCache&) = delete;

  const GlGeometry& get(const sg::Geometry& geometry, std::uint64_t frame);
  void sweep(std::uint64_t frame, std::uint64_t maxIdleFrames);

  std::size_t size() const { return entries_.size(); }
  std::uint64_t uploads() const { return uploads_; }
  std::vector<std::string> takeWarnings() { return std::exchange(warnings_, {}); }

 private:
  void upload(GlGeometry& entry);
  static void release(GlGeometry& entry);

  std::unordered_map<const sg::Geometry*, GlGeometry> entries_;
  std::uint64_t uploads_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace hes::render
