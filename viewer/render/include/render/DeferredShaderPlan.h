#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hes::render {

// Deferred ("visibility buffer") shading of a program, planned from its GLSL alone. A frame then
// draws the mesh once with a trivial shader that writes each pixel's triangle, and runs the
// program's own fragment shader once per covered pixel in a full-viewport pass, its inputs
// interpolated from the vertex shader's outputs captured with transform feedback. A software
// rasteriser such as llvmpipe shades whole 4x4 blocks, so small triangles waste most of a
// forward pass's lanes on pixels they do not cover; the resolve pass wastes none.
struct DeferredVarying {
  enum class Interpolation { Smooth, Flat, NoPerspective };
  std::string name;
  int components = 4;  // float, vec2, vec3, vec4
  Interpolation interpolation = Interpolation::Smooth;
};

struct DeferredShaderPlan {
  // The fragment shader's inputs in capture order: vertex v's input k is the vec4 at
  // v * stride() + 1 + k of the captured buffer, after its clip position at v * stride().
  std::vector<DeferredVarying> varyings;
  // For glTransformFeedbackVaryings (interleaved): gl_Position, then each input padded to a
  // vec4 with gl_SkipComponentsN (OpenGL 4.0).
  std::vector<std::string> captureNames;
  // The fragment shader with its inputs turned into globals that a prologue fills in from the
  // captured vertices of the pixel's triangle (see DeferredShaderPlan.cpp for its uniforms).
  std::string resolveFragment;

  int stride() const { return 1 + int(varyings.size()); }
};

// The uniforms of a resolve shader, set by the renderer.
struct DeferredUniform {
  static constexpr const char* kIds = "hes_DeferredIds";            // usampler2D, R32UI
  static constexpr const char* kIndices = "hes_DeferredIndices";    // usamplerBuffer, R32UI
  static constexpr const char* kVertices = "hes_DeferredVertices";  // samplerBuffer, RGBA32F
  static constexpr const char* kStride = "hes_DeferredStride";      // int, vec4s per vertex
  static constexpr const char* kOrigin = "hes_DeferredOrigin";      // ivec2, viewport corner
  static constexpr const char* kSize = "hes_DeferredViewport";      // vec2, viewport size
  // ivec2: the window pixel at the id texture's (0, 0): the viewport's corner when the texture
  // is the viewport's size, (0, 0) when it is the target framebuffer's.
  static constexpr const char* kIdOrigin = "hes_DeferredIdOrigin";
  // uint: the mesh's triangles; a larger id (another mesh's, or an earlier frame's, read by a
  // 2x2 quad's helper pixel beside the mesh) is taken for none.
  static constexpr const char* kTriangles = "hes_DeferredTriangles";
};

// The plan, or nothing (with the reason in `whyNot`) when the program cannot be shaded that way:
// an input that is not a float or vector, one the vertex shader does not write with the same
// type, a fragment shader that writes gl_FragDepth or reads what a resolve pass cannot know
// (gl_PrimitiveID, samples, interpolateAt...).
std::optional<DeferredShaderPlan> planDeferredShading(std::string_view vertexSource,
                                                      std::string_view fragmentSource,
                                                      std::string* whyNot = nullptr);

// The vertex shader of every resolve pass: one triangle over the viewport at the far plane.
extern const char* const kDeferredResolveVertex;
// The shaders of the triangle pass, drawn unindexed: each vertex's clip position fetched from
// the captured buffer (hes_Vertices, hes_Stride) through the index buffer (hes_Indices), and
// gl_VertexID / 3 + 1 written as the pixel's id.
extern const char* const kDeferredIdVertex;
extern const char* const kDeferredIdFragment;

}  // namespace hes::render
