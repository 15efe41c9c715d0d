#include "GeometryCache.h"

#include <cstring>
#include <utility>

#include "render/AttributeLocations.h"

namespace hes::render {
namespace {

using L = AttributeLocation;

// Modes OpenGL 3.3 core draws as they are; the others are split into triangles at upload.
bool nativeMode(sg::PrimitiveMode mode) {
  switch (mode) {
    case sg::PrimitiveMode::Quads:
    case sg::PrimitiveMode::QuadStrip:
    case sg::PrimitiveMode::Polygon:
      return false;
    default:
      return true;
  }
}

template <class T>
void appendBytes(std::vector<std::uint8_t>& bytes, const std::vector<T>& values) {
  const std::size_t at = bytes.size();
  bytes.resize(at + values.size() * sizeof(T));
  std::memcpy(bytes.data() + at, values.data(), values.size() * sizeof(T));
}

}  // namespace

GeometryCache::~GeometryCache() {
  for (auto& [key, entry] : entries_)
    release(entry);
}

const GlGeometry& GeometryCache::get(const sg::Geometry& geometry, std::uint64_t frame) {
  auto [it, inserted] = entries_.try_emplace(&geometry);
  GlGeometry& entry = it->second;
  if (inserted) {
    entry.geometry = sg::ref_ptr<const sg::Geometry>(&geometry);
    upload(entry);
  } else if (entry.revision != geometry.revision()) {
    upload(entry);
  }
  entry.lastFrame = frame;
  return entry;
}

void GeometryCache::sweep(std::uint64_t frame, std::uint64_t maxIdleFrames) {
  for (auto it = entries_.begin(); it != entries_.end();) {
    GlGeometry& entry = it->second;
    if (entry.geometry->referenceCount() == 1 || frame - entry.lastFrame > maxIdleFrames) {
      release(entry);
      it = entries_.erase(it);
    } else {
      ++it;
    }
  }
}

void GeometryCache::release(GlGeometry& entry) {
  if (entry.vao) glDeleteVertexArrays(1, &entry.vao);
  if (entry.vertexBuffer) glDeleteBuffers(1, &entry.vertexBuffer);
  if (entry.indexBuffer) glDeleteBuffers(1, &entry.indexBuffer);
  entry.vao = entry.vertexBuffer = entry.indexBuffer = 0;
}

void GeometryCache::upload(GlGeometry& entry) {
  const sg::Geometry& g = *entry.geometry;
  ++uploads_;
  entry.revision = g.revision();
  entry.draws.clear();
  entry.attributeMask = 0;
  entry.triangles = 0;
  entry.triangleList = false;
  entry.drawable = false;
  entry.constantColor = glm::vec4(1.0f);
  entry.constantNormal = glm::vec3(0.0f, 0.0f, 1.0f);
  if (std::string problem = g.validate(); !problem.empty()) {
    warnings_.push_back("geometry '" + g.name + "' is not drawn: " + problem);
    return;
  }
  if (!entry.vao) glGenVertexArrays(1, &entry.vao);
  if (!entry.vertexBuffer) glGenBuffers(1, &entry.vertexBuffer);
  if (!entry.indexBuffer) glGenBuffers(1, &entry.indexBuffer);
  glBindVertexArray(entry.vao);
  glBindBuffer(GL_ARRAY_BUFFER, entry.vertexBuffer);
  for (unsigned location = 0; location < L::kCount; ++location)
    glDisableVertexAttribArray(location);

  const std::size_t n = g.vertices.size();
  std::vector<std::uint8_t> bytes;
  struct Run {
    unsigned location;
    GLint components;
    std::size_t offset;
  };
  std::vector<Run> runs;
  auto add = [&](unsigned location, const auto& values, GLint components) {
    runs.push_back({location, components, bytes.size()});
    appendBytes(bytes, values);
    entry.attributeMask |= 1u << location;
  };
  add(L::kPosition, g.vertices, 3);
  if (g.normalBinding == sg::Binding::PerVertex && g.normals.size() == n)
    add(L::kNormal, g.normals, 3);
  else if (g.normalBinding != sg::Binding::Off && !g.normals.empty())
    entry.constantNormal = g.normals.front();
  if (g.colorBinding == sg::Binding::PerVertex && g.colors.size() == n)
    add(L::kColor, g.colors, 4);
  else if (g.colorBinding != sg::Binding::Off && !g.colors.empty())
    entry.constantColor = g.colors.front();
  if (g.tangents.size() == n) add(L::kTangent, g.tangents, 4);
  if (!g.texCoords.empty() && g.texCoords[0].size() == n) add(L::kTexCoord0, g.texCoords[0], 2);
  if (g.texCoords.size() > 1 && g.texCoords[1].size() == n) add(L::kTexCoord1, g.texCoords[1], 2);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes.size()), bytes.data(), GL_STATIC_DRAW);
  for (const Run& run : runs) {
    glEnableVertexAttribArray(run.location);
    glVertexAttribPointer(run.location, run.components, GL_FLOAT, GL_FALSE, 0,
                          reinterpret_cast<const void*>(run.offset));
  }

  std::vector<std::uint32_t> indices;
  for (const sg::PrimitiveSet& set : g.primitives) {
    entry.triangles += sg::triangleCount(set);
    if (set.size() == 0) continue;
    DrawCommand draw;
    if (!nativeMode(set.mode)) {
      draw.mode = GL_TRIANGLES;
      draw.indexed = true;
      draw.byteOffset = indices.size() * sizeof(std::uint32_t);
      sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        indices.insert(indices.end(), {a, b, c});
      });
      draw.count = GLsizei(indices.size() - draw.byteOffset / sizeof(std::uint32_t));
    } else if (set.indexed()) {
      draw.mode = GLenum(set.mode);
      draw.indexed = true;
      draw.byteOffset = indices.size() * sizeof(std::uint32_t);
      draw.count = GLsizei(set.indices.size());
      indices.insert(indices.end(), set.indices.begin(), set.indices.end());
    } else {
      draw.mode = GLenum(set.mode);
      draw.first = GLint(set.first);
      draw.count = GLsizei(set.count);
    }
    if (draw.count > 0) entry.draws.push_back(draw);
  }
  entry.vertexCount = GLsizei(n);
  entry.triangleList = !entry.draws.empty();
  std::uintptr_t next = 0;
  for (const DrawCommand& draw : entry.draws) {
    if (draw.mode != GL_TRIANGLES || !draw.indexed || draw.byteOffset != next)
      entry.triangleList = false;
    next = draw.byteOffset + std::uintptr_t(draw.count) * sizeof(std::uint32_t);
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, entry.indexBuffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  entry.drawable = true;
}

}  // namespace hes::render
