#include "DeferredPass.h"

#include <string>

#include "render/DeferredShaderPlan.h"

namespace hes::render {

void applyFaceCulling(sg::FaceCulling culling) {
  if (culling == sg::FaceCulling::Off) {
    glDisable(GL_CULL_FACE);
    return;
  }
  glEnable(GL_CULL_FACE);
  glCullFace(culling == sg::FaceCulling::Back    ? GL_BACK
             : culling == sg::FaceCulling::Front ? GL_FRONT
                                                 : GL_FRONT_AND_BACK);
}

namespace {

GLuint compile(GLenum stage, const char* source) {
  const GLuint id = glCreateShader(stage);
  glShaderSource(id, 1, &source, nullptr);
  glCompileShader(id);
  GLint ok = GL_FALSE;
  glGetShaderiv(id, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    glDeleteShader(id);
    return 0;
  }
  return id;
}

}  // namespace

DeferredPass::~DeferredPass() {
  for (Capture& c : captures_) {
    if (c.readers) glDeleteSync(c.readers);
    if (c.texture) glDeleteTextures(1, &c.texture);
    if (c.indexTexture) glDeleteTextures(1, &c.indexTexture);
    if (c.buffer) glDeleteBuffers(1, &c.buffer);
    if (c.vao) glDeleteVertexArrays(1, &c.vao);
  }
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (idTexture_) glDeleteTextures(1, &idTexture_);
  if (depthStencil_) glDeleteRenderbuffers(1, &depthStencil_);
  if (idProgram_) glDeleteProgram(idProgram_);
  if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
}

bool DeferredPass::initialize() {
  if (epoxy_gl_version() < 40) return false;
  GLint units = 0;
  glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
  if (units < 16) return false;
  firstUnit_ = units - 3;  // above the units state sets use
  const GLuint vertex = compile(GL_VERTEX_SHADER, kDeferredIdVertex);
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, kDeferredIdFragment);
  if (!vertex || !fragment) {
    if (vertex) glDeleteShader(vertex);
    if (fragment) glDeleteShader(fragment);
    return false;
  }
  idProgram_ = glCreateProgram();
  glAttachShader(idProgram_, vertex);
  glAttachShader(idProgram_, fragment);
  glLinkProgram(idProgram_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(idProgram_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) return false;
  triangleBase_ = glGetUniformLocation(idProgram_, "hes_TriangleBase");
  glGenFramebuffers(1, &framebuffer_);
  glGenVertexArrays(1, &emptyVao_);
  return true;
}

bool DeferredPass::targetFits() {
  if (glIsEnabled(GL_STENCIL_TEST)) return false;  // the caller's (interlaced stereo)
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  if (samples != 0) return false;
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  const GLenum depth = target == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
  const GLenum stencil = target == 0 ? GL_STENCIL : GL_STENCIL_ATTACHMENT;
  GLint depthBits = 0, stencilBits = 0, depthType = 0;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &depthType);
  if (depthType == GL_NONE) return false;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth,
                                        GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, stencil,
                                        GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
  // glBlitFramebuffer copies depth and stencil only between identical formats.
  return depthBits == 24 && stencilBits == 8;
}

void DeferredPass::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  if (!idTexture_) glGenTextures(1, &idTexture_);
  glActiveTexture(GL_TEXTURE0 + GLenum(firstUnit_));
  glBindTexture(GL_TEXTURE_2D, idTexture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, width, height, 0, GL_RED_INTEGER, GL_UNSIGNED_INT,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  if (!depthStencil_) glGenRenderbuffers(1, &depthStencil_);
  glBindRenderbuffer(GL_RENDERBUFFER, depthStencil_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, idTexture_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depthStencil_);
}

void DeferredPass::capture(std::size_t slot, const GlGeometry& geometry, int stride) {
  if (turn_.size() <= slot) {
    turn_.resize(slot + 1, 0);
    captures_.resize((slot + 1) * kRing);
  }
  turn_[slot] = (turn_[slot] + 1) % kRing;
  Capture& c = current(slot);
  if (c.readers) {
    glClientWaitSync(c.readers, GL_SYNC_FLUSH_COMMANDS_BIT, GLuint64(1000000000));
    glDeleteSync(c.readers);
    c.readers = nullptr;
  }
  const std::size_t bytes = std::size_t(geometry.vertexCount) * std::size_t(stride) * 16;
  if (!c.buffer) glGenBuffers(1, &c.buffer);
  if (bytes > c.bytes) {
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, c.buffer);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, GLsizeiptr(bytes), nullptr, GL_DYNAMIC_COPY);
    c.bytes = bytes;
  }
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, c.buffer);
  glBindVertexArray(geometry.vao);
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, geometry.vertexCount);
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);

  // The triangle pass reads the clip positions at the start of each captured vertex.
  if (!c.vao) glGenVertexArrays(1, &c.vao);
  glBindVertexArray(c.vao);
  glBindBuffer(GL_ARRAY_BUFFER, c.buffer);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride * 16, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, geometry.indexBuffer);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  c.stride = stride;
  if (c.indexBuffer != geometry.indexBuffer || !c.indexTexture) {
    if (!c.indexTexture) glGenTextures(1, &c.indexTexture);
    glBindTexture(GL_TEXTURE_BUFFER, c.indexTexture);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, geometry.indexBuffer);
    c.indexBuffer = geometry.indexBuffer;
  }
  if (!c.texture) glGenTextures(1, &c.texture);
  glBindTexture(GL_TEXTURE_BUFFER, c.texture);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, c.buffer);  // again: the buffer may have grown
  glBindTexture(GL_TEXTURE_BUFFER, 0);
}

void DeferredPass::drawTriangles(const std::vector<Slot>& slots, const glm::ivec4& viewport) {
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_);
  resize(viewport.z, viewport.w);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, viewport.z, viewport.w);
  GLboolean mask[4];
  glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);  // the id, whatever eye an anaglyph draws
  glDepthMask(GL_TRUE);
  glStencilMask(0xff);
  const GLuint noTriangle[4] = {0, 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 0, noTriangle);
  glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glUseProgram(idProgram_);
  for (std::size_t slot = 0; slot < slots.size(); ++slot) {
    const GlGeometry& g = *slots[slot].geometry;
    applyFaceCulling(slots[slot].culling);
    glStencilFunc(GL_ALWAYS, GLint(slot + 1), 0xff);
    glBindVertexArray(current(slot).vao);
    for (const DrawCommand& draw : g.draws) {
      glUniform1ui(triangleBase_, GLuint(draw.byteOffset / sizeof(std::uint32_t) / 3));
      glDrawElements(GL_TRIANGLES, draw.count, GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(draw.byteOffset));
    }
  }
  applyFaceCulling(sg::FaceCulling::Off);
  glBindVertexArray(0);
  glColorMask(mask[0], mask[1], mask[2], mask[3]);
}

void DeferredPass::copyDepthTo(const glm::ivec4& viewport, bool stencil) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(target_));
  glBlitFramebuffer(0, 0, viewport.z, viewport.w, viewport.x, viewport.y, viewport.x + viewport.z,
                    viewport.y + viewport.w,
                    GL_DEPTH_BUFFER_BIT | (stencil ? GL_STENCIL_BUFFER_BIT : 0u), GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target_));
  glViewport(viewport.x, viewport.y, viewport.z, viewport.w);
}

void DeferredPass::bindForResolve(std::size_t slot, const GlProgram& resolve,
                                  const glm::ivec4& viewport) {
  const Capture& c = current(slot);
  glActiveTexture(GL_TEXTURE0 + GLenum(firstUnit_));
  glBindTexture(GL_TEXTURE_2D, idTexture_);
  glBindSampler(GLuint(firstUnit_), 0);
  glActiveTexture(GL_TEXTURE0 + GLenum(firstUnit_ + 1));
  glBindTexture(GL_TEXTURE_BUFFER, c.texture);
  glActiveTexture(GL_TEXTURE0 + GLenum(firstUnit_ + 2));
  glBindTexture(GL_TEXTURE_BUFFER, c.indexTexture);
  const auto location = [&](const char* name) {
    auto it = resolve.uniforms.find(name);
    return it == resolve.uniforms.end() ? -1 : it->second.location;
  };
  glUniform1i(location(DeferredUniform::kIds), firstUnit_);
  glUniform1i(location(DeferredUniform::kVertices), firstUnit_ + 1);
  glUniform1i(location(DeferredUniform::kIndices), firstUnit_ + 2);
  glUniform1i(location(DeferredUniform::kStride), c.stride);
  glUniform2i(location(DeferredUniform::kOrigin), viewport.x, viewport.y);
  glUniform2f(location(DeferredUniform::kSize), float(viewport.z), float(viewport.w));
}

void DeferredPass::resolved(std::size_t slot) {
  Capture& c = current(slot);
  if (c.readers) glDeleteSync(c.readers);
  c.readers = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
}

void DeferredPass::unbindResolve() {
  for (int i = 0; i < 3; ++i) {
    glActiveTexture(GL_TEXTURE0 + GLenum(firstUnit_ + i));
    glBindTexture(i == 0 ? GL_TEXTURE_2D : GL_TEXTURE_BUFFER, 0);
  }
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace hes::render
