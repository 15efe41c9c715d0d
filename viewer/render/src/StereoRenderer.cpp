#include "render/StereoRenderer.h"

#include <epoxy/gl.h>

namespace hes::render {
namespace {

// A triangle over the whole viewport whose fragments survive on the rows the left eye owns:
// even rows counted from the viewport's top (OpenSceneGraph's row-interlace pattern on a frame
// of even height).
constexpr const char* kMaskVertex = R"(#version 330 core
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";
constexpr const char* kMaskFragment = R"(#version 330 core
uniform int hes_Origin;
uniform int hes_Height;
out vec4 color;
void main() {
  int rowFromTop = hes_Origin + hes_Height - 1 - int(gl_FragCoord.y);
  if ((rowFromTop & 1) != 0) discard;
  color = vec4(0.0);
}
)";

GLuint compile(GLenum stage, const char* source, std::string& error) {
  const GLuint id = glCreateShader(stage);
  glShaderSource(id, 1, &source, nullptr);
  glCompileShader(id);
  GLint ok = 0;
  glGetShaderiv(id, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(id, sizeof(log), nullptr, log);
    error = std::string("the stereo row mask shader does not compile: ") + log;
    glDeleteShader(id);
    return 0;
  }
  return id;
}

double aspectOf(const glm::ivec4& viewport) {
  return viewport.w > 0 ? double(viewport.z) / double(viewport.w) : 1.0;
}

}  // namespace

std::variant<std::unique_ptr<StereoRenderer>, std::string> StereoRenderer::create() {
  std::string error;
  const GLuint vertex = compile(GL_VERTEX_SHADER, kMaskVertex, error);
  if (!vertex) return error;
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, kMaskFragment, error);
  if (!fragment) {
    glDeleteShader(vertex);
    return error;
  }
  std::unique_ptr<StereoRenderer> out(new StereoRenderer());
  out->program_ = glCreateProgram();
  glAttachShader(out->program_, vertex);
  glAttachShader(out->program_, fragment);
  glLinkProgram(out->program_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint linked = 0;
  glGetProgramiv(out->program_, GL_LINK_STATUS, &linked);
  if (!linked) return std::string("the stereo row mask program does not link");
  out->originLocation_ = glGetUniformLocation(out->program_, "hes_Origin");
  out->heightLocation_ = glGetUniformLocation(out->program_, "hes_Height");
  glGenVertexArrays(1, &out->vao_);  // core profile draws need a bound VAO, even an empty one
  return out;
}

StereoRenderer::~StereoRenderer() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (program_) glDeleteProgram(program_);
}

bool StereoRenderer::quadBufferAvailable() {
  GLboolean stereo = GL_FALSE;
  glGetBooleanv(GL_STEREO, &stereo);
  return stereo == GL_TRUE;
}

StereoMode StereoRenderer::effectiveMode(const StereoSettings& settings, bool quadBuffer) {
  if (settings.mode != StereoMode::QuadBuffer || quadBuffer) return settings.mode;
  return settings.quadBufferFallback == StereoMode::QuadBuffer ? StereoMode::Anaglyph
                                                               : settings.quadBufferFallback;
}

glm::ivec4 StereoRenderer::eyeViewport(StereoMode mode, Eye eye, const glm::ivec4& viewport) {
  const bool left = eye == Eye::Left;
  if (mode == StereoMode::SideBySide) {
    const int leftWidth = viewport.z / 2;
    return left
               ? glm::ivec4(viewport.x, viewport.y, leftWidth, viewport.w)
               : glm::ivec4(viewport.x + leftWidth, viewport.y, viewport.z - leftWidth, viewport.w);
  }
  if (mode == StereoMode::OverUnder) {
    const int bottomHeight = viewport.w / 2;
    return left ? glm::ivec4(viewport.x, viewport.y + bottomHeight, viewport.z,
                             viewport.w - bottomHeight)
                : glm::ivec4(viewport.x, viewport.y, viewport.z, bottomHeight);
  }
  return viewport;
}

void StereoRenderer::drawRowMask(const glm::ivec4& viewport) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(viewport.x, viewport.y, viewport.z, viewport.w);
  glStencilMask(0xff);
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glViewport(viewport.x, viewport.y, viewport.z, viewport.w);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  glDisable(GL_DEPTH_TEST);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glUseProgram(program_);
  glUniform1i(originLocation_, viewport.y);
  glUniform1i(heightLocation_, viewport.w);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
}

void StereoRenderer::render(Renderer& renderer, const sg::Node& scene, const ViewCamera& camera,
                            const glm::ivec4& viewport, const StereoSettings& settings) {
  const StereoMode mode =
      effectiveMode(settings, settings.mode == StereoMode::QuadBuffer && quadBufferAvailable());
  lastMode_ = mode;
  StereoSettings used = settings;
  used.mode = mode;

  renderer.beginFrame(scene);
  const StereoCameras cameras(
      used, camera,
      StereoCameras::fusionDistanceTo(camera, renderer.drawList().bound, settings.screenDistance));
  const auto draw = [&](Eye eye, const glm::ivec4& area) {
    const EyeMatrices m = cameras.eye(eye, aspectOf(settings.splitOwnAspect ? area : viewport));
    renderer.drawView(m.view, m.projection, area);
  };

  switch (mode) {
    case StereoMode::Mono:
      Renderer::clear(viewport, camera.clearColor);
      draw(Eye::Left, viewport);
      break;
    case StereoMode::Anaglyph:
      // Red for the left eye, green and blue for the right, as osgUtil::SceneView.
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      Renderer::clear(viewport, camera.clearColor);
      glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
      draw(Eye::Left, viewport);
      Renderer::clear(viewport, camera.clearColor, false, true);
      glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
      draw(Eye::Right, viewport);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      break;
    case StereoMode::SideBySide:
    case StereoMode::OverUnder:
      Renderer::clear(viewport, camera.clearColor);
      {
        // The halves do not overlap: both eyes in one call, so that deferred shading runs each
        // pass for both.
        std::vector<Renderer::View> views;
        for (Eye eye : {Eye::Left, Eye::Right}) {
          const glm::ivec4 area = eyeViewport(mode, eye, viewport);
          const EyeMatrices m =
              cameras.eye(eye, aspectOf(settings.splitOwnAspect ? area : viewport));
          views.push_back({m.view, m.projection, area});
        }
        renderer.drawViews(views);
      }
      break;
    case StereoMode::Interlaced:
      // Each pixel belongs to one eye, so one depth clear serves both.
      Renderer::clear(viewport, camera.clearColor);
      drawRowMask(viewport);
      glEnable(GL_STENCIL_TEST);
      glStencilFunc(GL_EQUAL, 1, 0xff);
      draw(Eye::Left, viewport);
      glStencilFunc(GL_NOTEQUAL, 1, 0xff);
      draw(Eye::Right, viewport);
      glDisable(GL_STENCIL_TEST);
      break;
    case StereoMode::QuadBuffer:
      glDrawBuffer(GL_BACK_LEFT);
      Renderer::clear(viewport, camera.clearColor);
      draw(Eye::Left, viewport);
      glDrawBuffer(GL_BACK_RIGHT);
      Renderer::clear(viewport, camera.clearColor);
      draw(Eye::Right, viewport);
      glDrawBuffer(GL_BACK);
      break;
  }
  renderer.endFrame();
}

}  // namespace hes::render
