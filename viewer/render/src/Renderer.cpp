#include "render/Renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <glm/gtc/type_ptr.hpp>
#include <numeric>
#include <unordered_set>

#include "DeferredPass.h"
#include "GeometryCache.h"
#include "ProgramCache.h"
#include "TextureCache.h"
#include "render/AttributeLocations.h"
#include "render/DrawListVisitor.h"

namespace hes::render {
namespace {

// The dent's uniforms in eye space, where the wet-liver shader works.
void setIndentation(const GlProgram& program, const Indentation& dent, const glm::dmat4& view) {
  const glm::vec3 center(view * glm::dvec4(dent.center, 1.0));
  const glm::dvec3 pushed = glm::dmat3(view) * dent.direction;
  const double length = glm::length(pushed);
  const glm::vec3 direction = length > 0.0 ? glm::vec3(pushed / length) : glm::vec3(0, 0, -1);
  const bool on = dent.depth > 0.0 && dent.tipRadius > 0.0 && length > 0.0;
  if (GLint l = program.builtin(Builtin::IndentCenter); l >= 0)
    glUniform3fv(l, 1, glm::value_ptr(center));
  if (GLint l = program.builtin(Builtin::IndentDirection); l >= 0)
    glUniform3fv(l, 1, glm::value_ptr(direction));
  if (GLint l = program.builtin(Builtin::IndentDepth); l >= 0)
    glUniform1f(l, on ? float(dent.depth) : 0.0f);
  if (GLint l = program.builtin(Builtin::IndentTipRadius); l >= 0)
    glUniform1f(l, on ? float(dent.tipRadius) : 1.0f);
}

using L = AttributeLocation;

struct BoundTexture {
  unsigned unit;
  GLuint texture;
  GLuint sampler;
  friend auto operator<=>(const BoundTexture&, const BoundTexture&) = default;
};

struct BoundUniform {
  GLint location;
  const sg::Uniform* uniform;
};

// A resolved state turned into GL names, once per state per frame.
struct PreparedState {
  const GlProgram* program = nullptr;
  std::vector<BoundTexture> textures;
  int textureMask = 0;
  std::vector<BoundUniform> uniforms;
  sg::FaceCulling faceCulling = sg::FaceCulling::Off;
};

bool compatible(GLenum type, const sg::UniformValue& value) {
  switch (value.index()) {
    case 0:  // bool
    case 1:  // int: also sampler units
      return type != GL_FLOAT && type != GL_FLOAT_VEC2 && type != GL_FLOAT_VEC3 &&
             type != GL_FLOAT_VEC4 && type != GL_FLOAT_MAT3 && type != GL_FLOAT_MAT4 &&
             type != GL_FLOAT_MAT2;
    case 2:
      return type == GL_FLOAT;
    case 3:
      return type == GL_FLOAT_VEC2;
    case 4:
      return type == GL_FLOAT_VEC3;
    case 5:
      return type == GL_FLOAT_VEC4;
    case 6:
      return type == GL_FLOAT_MAT3;
    case 7:
      return type == GL_FLOAT_MAT4;
    default:
      return false;
  }
}

void setUniform(GLint location, const sg::UniformValue& value) {
  std::visit(
      [location](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>)
          glUniform1i(location, v ? 1 : 0);
        else if constexpr (std::is_same_v<T, int>)
          glUniform1i(location, v);
        else if constexpr (std::is_same_v<T, float>)
          glUniform1f(location, v);
        else if constexpr (std::is_same_v<T, glm::vec2>)
          glUniform2fv(location, 1, glm::value_ptr(v));
        else if constexpr (std::is_same_v<T, glm::vec3>)
          glUniform3fv(location, 1, glm::value_ptr(v));
        else if constexpr (std::is_same_v<T, glm::vec4>)
          glUniform4fv(location, 1, glm::value_ptr(v));
        else if constexpr (std::is_same_v<T, glm::mat3>)
          glUniformMatrix3fv(location, 1, GL_FALSE, glm::value_ptr(v));
        else
          glUniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(v));
      },
      value);
}

void setMatrix(GLint location, const glm::dmat4& m) {
  if (location < 0) return;
  const glm::mat4 f(m);
  glUniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(f));
}

}  // namespace

struct Renderer::PreparedFrame {
  std::vector<PreparedState> states;
  std::vector<std::size_t> order;  // indices into the draw list's items, in draw order
};

std::variant<std::unique_ptr<Renderer>, std::string> Renderer::create(ShaderLibrary shaders) {
  std::unique_ptr<Renderer> renderer(new Renderer(std::move(shaders)));
  std::string error;
  if (!renderer->programs_->initialize(error)) return "default program: " + error;
  renderer->deferred_ = std::make_unique<DeferredPass>();
  if (!renderer->deferred_->initialize()) renderer->deferred_.reset();
  const std::string name = renderer->glRenderer();
  renderer->softwareRasterizer_ =
      name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos;
  return renderer;
}

Renderer::Renderer(ShaderLibrary shaders)
    : programs_(std::make_unique<ProgramCache>(std::move(shaders))),
      geometries_(std::make_unique<GeometryCache>()),
      textures_(std::make_unique<TextureCache>()) {}

Renderer::~Renderer() = default;

void Renderer::render(const sg::Node& scene, const ViewCamera& camera, const glm::ivec4& viewport) {
  beginFrame(scene);
  clear(viewport, camera.clearColor);
  const double aspect = viewport.w > 0 ? double(viewport.z) / double(viewport.w) : 1.0;
  drawView(camera.viewMatrix, camera.projectionMatrix(aspect), viewport);
  endFrame();
}

void Renderer::clear(const glm::ivec4& viewport, const glm::vec4& color, bool clearColor,
                     bool clearDepth) {
  // Stencil with depth: deferred shading expects it 0, and a packed depth-stencil buffer clears
  // fastest whole.
  const GLbitfield mask = (clearColor ? GL_COLOR_BUFFER_BIT : 0u) |
                          (clearDepth ? GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT : 0u);
  if (mask == 0) return;
  // glClear ignores the viewport: the scissor keeps a half's clear out of the other half.
  glEnable(GL_SCISSOR_TEST);
  glScissor(viewport.x, viewport.y, viewport.z, viewport.w);
  glClearColor(color.r, color.g, color.b, color.a);
  glDepthMask(GL_TRUE);
  glStencilMask(0xff);
  glClearStencil(0);
  glClear(mask);
  glDisable(GL_SCISSOR_TEST);
}

void Renderer::beginFrame(const sg::Node& scene) {
  ++frame_;
  stats_ = {};
  buildDrawList(scene, list_, settings.traversalMask);
  stats_.drawItems = list_.items.size();
  if (!prepared_) prepared_ = std::make_unique<PreparedFrame>();

  std::vector<PreparedState>& prepared = prepared_->states;
  prepared.assign(list_.states.size(), PreparedState{});
  for (std::size_t i = 0; i < list_.states.size(); ++i) {
    const ResolvedState& state = list_.states[i];
    PreparedState& p = prepared[i];
    p.program = &programs_->get(state.program);
    p.faceCulling = state.faceCulling;
    for (const auto& [unit, texture] : state.textures) {
      const GLuint id = textures_->texture(*texture, frame_);
      if (id == 0) continue;
      p.textures.push_back({unit, id, textures_->sampler(*texture)});
      if (unit < 31) p.textureMask |= 1 << unit;
    }
    for (const sg::Uniform* uniform : state.uniforms) {
      auto found = p.program->uniforms.find(uniform->name);
      if (found == p.program->uniforms.end()) continue;  // meant for another program
      if (!compatible(found->second.type, uniform->value)) continue;
      p.uniforms.push_back({found->second.location, uniform});
    }
  }

  // Program first, then textures: the changes that cost most happen least.
  std::vector<std::size_t>& order = prepared_->order;
  order.resize(list_.items.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const PreparedState& pa = prepared[list_.items[a].state];
    const PreparedState& pb = prepared[list_.items[b].state];
    if (pa.program->id != pb.program->id) return pa.program->id < pb.program->id;
    if (pa.textures != pb.textures) return pa.textures < pb.textures;
    return list_.items[a].state < list_.items[b].state;
  });
}

namespace {

// What every program in a view gets when it is bound.
struct ViewUniforms {
  glm::dmat4 view;
  glm::dmat4 projection;
  glm::ivec4 viewport;
  glm::vec3 sceneCenter;
  float sceneRadius;
};

void setViewUniforms(const GlProgram& program, const ViewUniforms& v,
                     const RenderSettings& settings) {
  setMatrix(program.builtin(Builtin::ViewMatrix), v.view);
  setMatrix(program.builtin(Builtin::ProjectionMatrix), v.projection);
  if (GLint l = program.builtin(Builtin::SceneCenter); l >= 0)
    glUniform3fv(l, 1, glm::value_ptr(v.sceneCenter));
  if (GLint l = program.builtin(Builtin::SceneRadius); l >= 0) glUniform1f(l, v.sceneRadius);
  if (GLint l = program.builtin(Builtin::ViewportSize); l >= 0)
    glUniform2f(l, float(v.viewport.z), float(v.viewport.w));
  if (GLint l = program.builtin(Builtin::SpecularEnabled); l >= 0)
    glUniform1i(l, settings.specular ? 1 : 0);
  if (GLint l = program.builtin(Builtin::NormalMapEnabled); l >= 0)
    glUniform1i(l, settings.normalMap ? 1 : 0);
  setIndentation(program, settings.indentation, v.view);
}

void setItemUniforms(const GlProgram& program, const ViewUniforms& v, const glm::dmat4& model,
                     const GlGeometry& geometry) {
  const glm::dmat4 modelView = v.view * model;
  setMatrix(program.builtin(Builtin::ModelMatrix), model);
  setMatrix(program.builtin(Builtin::ModelViewMatrix), modelView);
  setMatrix(program.builtin(Builtin::ModelViewProjectionMatrix), v.projection * modelView);
  if (GLint l = program.builtin(Builtin::NormalMatrix); l >= 0) {
    const glm::mat3 normal(glm::transpose(glm::inverse(glm::dmat3(modelView))));
    glUniformMatrix3fv(l, 1, GL_FALSE, glm::value_ptr(normal));
  }
  if (GLint l = program.builtin(Builtin::AttributeMask); l >= 0)
    glUniform1i(l, int(geometry.attributeMask));
}

void bindTextures(const std::vector<BoundTexture>& textures, FrameStatistics& stats) {
  for (const BoundTexture& t : textures) {
    glActiveTexture(GL_TEXTURE0 + t.unit);
    glBindTexture(GL_TEXTURE_2D, t.texture);
    glBindSampler(t.unit, t.sampler);
    ++stats.textureBinds;
  }
}

// Constant attribute values are context state, not VAO state: set them per draw.
void setConstantAttributes(const GlGeometry& geometry) {
  if (!(geometry.attributeMask & (1u << L::kNormal)))
    glVertexAttrib3fv(L::kNormal, glm::value_ptr(geometry.constantNormal));
  if (!(geometry.attributeMask & (1u << L::kColor)))
    glVertexAttrib4fv(L::kColor, glm::value_ptr(geometry.constantColor));
  if (!(geometry.attributeMask & (1u << L::kTexCoord0))) glVertexAttrib2f(L::kTexCoord0, 0, 0);
  if (!(geometry.attributeMask & (1u << L::kTexCoord1))) glVertexAttrib2f(L::kTexCoord1, 0, 0);
  if (!(geometry.attributeMask & (1u << L::kTangent))) glVertexAttrib4f(L::kTangent, 1, 0, 0, 1);
}

}  // namespace

bool Renderer::shadesDeferred() const {
  if (!deferred_) return false;
  if (settings.shading == Shading::Automatic) return softwareRasterizer_;
  return settings.shading == Shading::Deferred;
}

void Renderer::drawView(const glm::dmat4& view, const glm::dmat4& projection,
                        const glm::ivec4& viewport) {
  drawViews({View{view, projection, viewport}});
}

namespace {

bool overlap(const glm::ivec4& a, const glm::ivec4& b) {
  return a.x < b.x + b.z && b.x < a.x + a.z && a.y < b.y + b.w && b.y < a.y + a.w;
}

ViewUniforms uniformsOf(const Renderer::View& view, const DrawList& list) {
  return {view.view, view.projection, view.viewport,
          glm::vec3(list.bound.valid() ? list.bound.center() : glm::dvec3(0.0)),
          float(list.bound.radius())};
}

}  // namespace

void Renderer::drawViews(const std::vector<View>& views) {
  if (!prepared_ || views.empty()) return;  // no beginFrame yet
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glPolygonMode(GL_FRONT_AND_BACK, settings.wireframe ? GL_LINE : GL_FILL);
  std::vector<bool> deferred(list_.items.size(), false);
  if (shadesDeferred() && !settings.wireframe && deferred_->beginView()) {
    // The copy path's id texture and depth are one view's size: one view at a time.
    bool shared = views.size() == 1 ||
                  (views.size() <= DeferredPass::kMaxViews && deferred_->drawsIntoTarget());
    for (std::size_t i = 0; i < views.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        shared = shared && !overlap(views[i].viewport, views[j].viewport);
    if (shared) {
      drawDeferred(views, deferred);
    } else {
      for (const View& view : views) {  // each view's passes in turn, then its forward draws
        std::vector<bool> own(list_.items.size(), false);
        drawDeferred({view}, own);
        drawForward(view, own);
      }
      return;
    }
  }
  for (const View& view : views)
    drawForward(view, deferred);
}

void Renderer::drawDeferred(const std::vector<View>& views, std::vector<bool>& deferred) {
  const std::vector<PreparedState>& prepared = prepared_->states;
  // Large triangle meshes whose program has a resolve pass are captured, drawn as triangles
  // and shaded here; the forward pass draws everything else after them, against their depth.
  std::vector<DeferredPass::Slot> slots;
  std::vector<std::size_t> slotItems;
  for (std::size_t index : prepared_->order) {
    const DrawItem& item = list_.items[index];
    const PreparedState& state = prepared[item.state];
    if (!state.program->resolve || slots.size() == DeferredPass::kMaxItems) continue;
    const GlGeometry& geometry = geometries_->get(*item.geometry, frame_);
    if (!geometry.drawable || !geometry.triangleList ||
        geometry.triangles < settings.deferredMinTriangles)
      continue;
    slots.push_back({&geometry, state.faceCulling});
    slotItems.push_back(index);
    deferred[index] = true;
  }
  if (slots.empty()) return;
  const std::size_t n = slots.size();

  // 1. Each view's vertex outputs and triangles, the views in turn: a software rasteriser can
  // start on one view's triangles while this thread captures the next's.
  for (std::size_t v = 0; v < views.size(); ++v) {
    const ViewUniforms u = uniformsOf(views[v], list_);
    glViewport(u.viewport.x, u.viewport.y, u.viewport.z, u.viewport.w);
    GLuint currentProgram = 0;
    for (std::size_t slot = 0; slot < n; ++slot) {
      const DrawItem& item = list_.items[slotItems[slot]];
      const PreparedState& state = prepared[item.state];
      const GlProgram& program = *state.program;
      if (program.id != currentProgram) {
        glUseProgram(program.id);
        currentProgram = program.id;
        ++stats_.programChanges;
        setViewUniforms(program, u, settings);
      }
      bindTextures(state.textures, stats_);  // a vertex shader may sample them too
      if (GLint l = program.builtin(Builtin::TextureMask); l >= 0)
        glUniform1i(l, state.textureMask);
      for (const BoundUniform& bound : state.uniforms)
        setUniform(bound.location, bound.uniform->value);
      setItemUniforms(program, u, item.matrix, *slots[slot].geometry);
      setConstantAttributes(*slots[slot].geometry);
      deferred_->capture(v * n + slot, *slots[slot].geometry, program.captureStride);
      ++stats_.deferredItems;
      stats_.drawCalls += slots[slot].geometry->draws.size();
      stats_.triangles += slots[slot].geometry->triangles;
    }
    deferred_->drawTriangles(slots, v * n, u.viewport);
    if (v + 1 < views.size()) glFlush();
  }
  // 2. Every view's shading.
  for (std::size_t v = 0; v < views.size(); ++v) {
    const ViewUniforms u = uniformsOf(views[v], list_);
    deferred_->beginResolve(u.viewport, n);
    glBindVertexArray(deferred_->emptyVertexArray());
    GLuint currentProgram = 0;
    for (std::size_t slot = 0; slot < n; ++slot) {
      const DrawItem& item = list_.items[slotItems[slot]];
      const PreparedState& state = prepared[item.state];
      const GlProgram& resolve = *state.program->resolve;
      if (resolve.id != currentProgram) {
        glUseProgram(resolve.id);
        currentProgram = resolve.id;
        ++stats_.programChanges;
        setViewUniforms(resolve, u, settings);
      }
      setItemUniforms(resolve, u, item.matrix, *slots[slot].geometry);
      bindTextures(state.textures, stats_);
      if (GLint l = resolve.builtin(Builtin::TextureMask); l >= 0)
        glUniform1i(l, state.textureMask);
      for (const BoundUniform& bound : state.uniforms) {
        auto found = resolve.uniforms.find(bound.uniform->name);
        if (found != resolve.uniforms.end() && compatible(found->second.type, bound.uniform->value))
          setUniform(found->second.location, bound.uniform->value);
      }
      deferred_->bindForResolve(v * n + slot, slot, resolve, u.viewport);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      deferred_->resolved(v * n + slot);
      ++stats_.drawCalls;
    }
    deferred_->endResolve();
  }
  glBindVertexArray(0);
  glUseProgram(0);
}

void Renderer::drawForward(const View& view, const std::vector<bool>& deferred) {
  const std::vector<PreparedState>& prepared = prepared_->states;
  const ViewUniforms v = uniformsOf(view, list_);
  glViewport(v.viewport.x, v.viewport.y, v.viewport.z, v.viewport.w);
  sg::FaceCulling currentCulling = sg::FaceCulling::Off;
  glDisable(GL_CULL_FACE);
  GLuint currentProgram = 0;
  std::size_t currentState = std::size_t(-1);
  for (std::size_t index : prepared_->order) {
    if (deferred[index]) continue;
    const DrawItem& item = list_.items[index];
    const PreparedState& state = prepared[item.state];
    const GlProgram& program = *state.program;
    if (program.id != currentProgram) {
      glUseProgram(program.id);
      currentProgram = program.id;
      currentState = std::size_t(-1);
      ++stats_.programChanges;
      setViewUniforms(program, v, settings);
    }
    if (item.state != currentState) {
      currentState = item.state;
      if (state.faceCulling != currentCulling) {
        currentCulling = state.faceCulling;
        applyFaceCulling(currentCulling);
      }
      bindTextures(state.textures, stats_);
      if (GLint l = program.builtin(Builtin::TextureMask); l >= 0)
        glUniform1i(l, state.textureMask);
      for (const BoundUniform& u : state.uniforms)
        setUniform(u.location, u.uniform->value);
    }
    const GlGeometry& geometry = geometries_->get(*item.geometry, frame_);
    if (!geometry.drawable) continue;
    setItemUniforms(program, v, item.matrix, geometry);
    setConstantAttributes(geometry);
    glBindVertexArray(geometry.vao);
    for (const DrawCommand& draw : geometry.draws) {
      if (draw.indexed)
        glDrawElements(draw.mode, draw.count, GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(draw.byteOffset));
      else
        glDrawArrays(draw.mode, draw.first, draw.count);
      ++stats_.drawCalls;
    }
    stats_.triangles += geometry.triangles;
  }
  glBindVertexArray(0);
  glUseProgram(0);
  if (currentCulling != sg::FaceCulling::Off) glDisable(GL_CULL_FACE);  // overlays draw after
}

void Renderer::endFrame() {
  geometries_->sweep(frame_, settings.maxIdleFrames);
  textures_->sweep(frame_, settings.maxIdleFrames);
}

void Renderer::finish() {
  glFinish();
}

std::size_t Renderer::cachedGeometries() const {
  return geometries_->size();
}
std::size_t Renderer::cachedTextures() const {
  return textures_->size();
}
std::size_t Renderer::cachedPrograms() const {
  return programs_->size();
}
std::uint64_t Renderer::geometryUploads() const {
  return geometries_->uploads();
}
std::uint64_t Renderer::textureUploads() const {
  return textures_->uploads();
}

std::string Renderer::glRenderer() const {
  const auto* text = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return text ? text : "";
}

std::vector<std::string> Renderer::takeWarnings() {
  std::vector<std::string> out = programs_->takeWarnings();
  for (auto& w : geometries_->takeWarnings())
    out.push_back(std::move(w));
  for (auto& w : textures_->takeWarnings())
    out.push_back(std::move(w));
  return out;
}

}  // namespace hes::render
