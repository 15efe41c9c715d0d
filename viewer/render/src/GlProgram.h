#pragma once

#include <epoxy/gl.h>

#include <array>
#include <memory>
#include <string>
#include <unordered_map>

namespace hes::render {

enum class Builtin {
  ModelMatrix,
  ViewMatrix,
  ProjectionMatrix,
  ModelViewMatrix,
  ModelViewProjectionMatrix,
  NormalMatrix,
  AttributeMask,
  TextureMask,
  SceneCenter,
  SceneRadius,
  ViewportSize,
  SpecularEnabled,
  NormalMapEnabled,
  IndentCenter,
  IndentDirection,
  IndentDepth,
  IndentTipRadius,
  Count
};

struct ActiveUniform {
  GLint location = -1;
  GLenum type = 0;
};

// A linked program and what it declares: the built-in uniform locations (-1 when absent) and
// every active uniform by name, for the state set's uniforms.
struct GlProgram {
  GLuint id = 0;
  std::string name;
  std::array<GLint, std::size_t(Builtin::Count)> builtins{};
  std::unordered_map<std::string, ActiveUniform> uniforms;
  // Deferred shading (DeferredShaderPlan.h), where it was planned and built: this program was
  // linked to capture its vertex outputs, `captureStride` vec4s per vertex, and `resolve` is its
  // fragment shader run over the pixels of a triangle pass.
  std::unique_ptr<GlProgram> resolve;
  int captureStride = 0;

  GLint builtin(Builtin b) const { return builtins[std::size_t(b)]; }
};

}  // namespace hes::render
