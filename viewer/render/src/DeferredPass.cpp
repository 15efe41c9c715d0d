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
    if (c.vao) glDeleteVertexArrays(1, &c.vao);
    if (c.texture) glDeleteTextures(1, &c.texture);
    if (c.indexTexture) glDeleteTextures(1, &c.indexTexture);
    if (c.buffer) glDeleteBuffers(1, &c.buffer);
  }
  for (Ids* ids : {&own_, &directIds_}) {
    if (ids->framebuffer) glDeleteFramebuffers(1, &ids->framebuffer);
    if (ids->texture) glDeleteTextures(1, &ids->texture);
  }
  if (own_.depthStencil) glDeleteRenderbuffers(1, &own_.depthStencil);  // the target owns the other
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
  idStride_ = glGetUniformLocation(idProgram_, "hes_Stride");
  glUseProgram(idProgram_);
  glUniform1i(glGetUniformLocation(idProgram_, "hes_Vertices"), firstUnit_ + 1);
  glUseProgram(0);
  glGenFramebuffers(1, &own_.framebuffer);
  glGenFramebuffers(1, &directIds_.framebuffer);
  glGenVertexArrays(1, &emptyVao_);
  return true;
}

bool DeferredPass::beginView() {
  if (glIsEnabled(GL_STENCIL_TEST)) return false;  // the caller's (interlaced stereo)
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  if (samples != 0) return false;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_);
  const GLenum depth = target_ == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
  const GLenum stencil = target_ == 0 ? GL_STENCIL : GL_STENCIL_ATTACHMENT;
  GLint depthBits = 0, stencilBits = 0, depthType = 0;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &depthType);
  if (depthType == GL_NONE) return false;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth,
                                        GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, stencil,
                                        GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
  if (stencilBits != 8) return false;
  direct_ = attachTarget();
  // glBlitFramebuffer copies depth and stencil only between identical formats.
  return direct_ || depthBits == 24;
}

void DeferredPass::sizeIdTexture(Ids& ids, int width, int height) {
  if (width == ids.width && height == ids.height && ids.texture) return;
  ids.width = width;
  ids.height = height;
  if (!ids.texture) glGenTextures(1, &ids.texture);
  glBindTexture(GL_TEXTURE_2D, ids.texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, width, height, 0, GL_RED_INTEGER, GL_UNSIGNED_INT,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, ids.framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, ids.texture, 0);
}

void DeferredPass::resizeOwn(int width, int height) {
  if (width == own_.width && height == own_.height && own_.texture) return;
  glActiveTexture(GL_TEXTURE0 + GLenum(firstUnit_));
  sizeIdTexture(own_, width, height);
  if (!own_.depthStencil) glGenRenderbuffers(1, &own_.depthStencil);
  glBindRenderbuffer(GL_RENDERBUFFER, own_.depthStencil);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, own_.framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            own_.depthStencil);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target_));
}

bool DeferredPass::attachTarget() {
  if (target_ == 0) return false;  // a window's depth belongs to no framebuffer object
  GLint depthType = 0, depthName = 0, stencilType = 0, stencilName = 0;
  const auto attachment = [](GLenum point, GLint& type, GLint& name) {
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, point,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, point,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
  };
  attachment(GL_DEPTH_ATTACHMENT, depthType, depthName);
  attachment(GL_STENCIL_ATTACHMENT, stencilType, stencilName);
  if (depthType != GL_RENDERBUFFER || stencilType != GL_RENDERBUFFER || depthName != stencilName)
    return false;
  GLint width = 0, height = 0;
  glBindRenderbuffer(GL_RENDERBUFFER, GLuint(depthName));
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &width);
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_HEIGHT, &height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  if (width <= 0 || height <= 0) return false;
  const bool changed = directIds_.depthStencil != GLuint(depthName) || width != directIds_.width ||
                       height != directIds_.height;
  if (!changed) return true;
  glActiveTexture(GL_TEXTURE0 + GLenum(firstUnit_));
  sizeIdTexture(directIds_, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, directIds_.framebuffer);
  // The renderbuffer's name is looked up when attached: attached again whenever the target's
  // changed, in case the name was freed and given to a new one.
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            GLuint(depthName));
  directIds_.depthStencil = GLuint(depthName);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target_));
  if (!complete) directIds_.depthStencil = 0;
  return complete;
}

void DeferredPass::capture(std::size_t capture, const GlGeometry& geometry, int stride) {
  if (turn_.size() <= capture) {
    turn_.resize(capture + 1, 0);
    captures_.resize((capture + 1) * kRing);
  }
  turn_[capture] = (turn_[capture] + 1) % kRing;
  Capture& c = current(capture);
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
  glBindVertexArray(0);
  c.stride = stride;
  c.triangles = geometry.triangles;
  if (c.indexBuffer != geometry.indexBuffer || !c.indexTexture) {
    if (!c.indexTexture) glGenTextures(1, &c.indexTexture);
    glBindTexture(GL_TEXTURE_BUFFER, c.indexTexture);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, geometry.indexBuffer);
    c.indexBuffer = geometry.indexBuffer;
    // The triangle pass reads the indices as a vertex attribute.
    if (!c.vao) glGenVertexArrays(1, &c.vao);
    glBindVertexArray(c.vao);
    glBindBuffer(GL_ARRAY_BUFFER, geometry.indexBuffer);
    glEnableVertexAttribArray(0);
    glVertexAttribIPointer(0, 1, GL_UNSIGNED_INT, 0, nullptr);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }
  if (!c.texture) glGenTextures(1, &c.texture);
  glBindTexture(GL_TEXTURE_BUFFER, c.texture);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, c.buffer);  // again: the buffer may have grown
  glBindTexture(GL_TEXTURE_BUFFER, 0);
}

void DeferredPass::drawTriangles(const std::vector<Slot>& slots, std::size_t firstCapture,
                                 const glm::ivec4& viewport) {
  glStencilMask(0xff);
  glDepthMask(GL_TRUE);
  if (direct_) {
    glBindFramebuffer(GL_FRAMEBUFFER, directIds_.framebuffer);
    // No clear: the depth is the target's, and ids are read only where the stencil has a slot.
  } else {
    resizeOwn(viewport.z, viewport.w);
    glBindFramebuffer(GL_FRAMEBUFFER, own_.framebuffer);
    glViewport(0, 0, viewport.z, viewport.w);
    glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
  }
  GLboolean mask[4];
  glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);  // the id, whatever eye an anaglyph draws
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glUseProgram(idProgram_);
  for (std::size_t slot = 0; slot < slots.size(); ++slot) {
    const GlGeometry& g = *slots[slot].geometry;
    applyFaceCulling(slots[slot].culling);
    glStencilFunc(GL_ALWAYS, GLint(slot + 1), 0xff);
    const Capture& c = current(firstCapture + slot);
    glActiveTexture(GL_TEXTURE0 + GLenum(firstUnit_ + 1));
    glBindTexture(GL_TEXTURE_BUFFER, c.texture);
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(idStride_, c.stride);
    glBindVertexArray(c.vao);
    // Not indexed: each vertex reads its index as an attribute; its triangle is gl_VertexID / 3.
    for (const DrawCommand& draw : g.draws)
      glDrawArrays(GL_TRIANGLES, GLint(draw.byteOffset / sizeof(std::uint32_t)), draw.count);
  }
  applyFaceCulling(sg::FaceCulling::Off);
  glBindVertexArray(0);
  glColorMask(mask[0], mask[1], mask[2], mask[3]);
}

void DeferredPass::beginResolve(const glm::ivec4& viewport, std::size_t slots) {
  // Copying one mesh's depth is enough: the resolve then passes where the depth is nearer
  // than its triangle at the far plane (llvmpipe copies stencil through a shader, ~5 ms).
  const bool bySlot = direct_ || slots > 1;
  if (!direct_) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, own_.framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(target_));
    glBlitFramebuffer(0, 0, viewport.z, viewport.w, viewport.x, viewport.y, viewport.x + viewport.z,
                      viewport.y + viewport.w,
                      GL_DEPTH_BUFFER_BIT | (bySlot ? GL_STENCIL_BUFFER_BIT : 0u), GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target_));
  glViewport(viewport.x, viewport.y, viewport.z, viewport.w);
  glDepthMask(GL_FALSE);
  if (bySlot) {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);  // each pixel shaded once, the stencil left 0
  } else {
    glDisable(GL_STENCIL_TEST);  // the triangle pass's: the target's stencil holds no slots
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
  }
}

void DeferredPass::bindForResolve(std::size_t capture, std::size_t slot, const GlProgram& resolve,
                                  const glm::ivec4& viewport) {
  const Capture& c = current(capture);
  glActiveTexture(GL_TEXTURE0 + GLenum(firstUnit_));
  glBindTexture(GL_TEXTURE_2D, direct_ ? directIds_.texture : own_.texture);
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
  glUniform2i(location(DeferredUniform::kIdOrigin), direct_ ? 0 : viewport.x,
              direct_ ? 0 : viewport.y);
  glUniform1ui(location(DeferredUniform::kTriangles), GLuint(c.triangles));
  glStencilFunc(GL_EQUAL, GLint(slot + 1), 0xff);
}

void DeferredPass::resolved(std::size_t capture) {
  Capture& c = current(capture);
  if (c.readers) glDeleteSync(c.readers);
  c.readers = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
}

void DeferredPass::endResolve() {
  for (int i = 0; i < 3; ++i) {
    glActiveTexture(GL_TEXTURE0 + GLenum(firstUnit_ + i));
    glBindTexture(i == 0 ? GL_TEXTURE_2D : GL_TEXTURE_BUFFER, 0);
  }
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
}

}  // namespace hes::render
