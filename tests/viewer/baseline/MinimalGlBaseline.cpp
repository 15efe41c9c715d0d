// hes-gl-baseline FILE WxH FRAMES [OUTPUT.png]: the yardstick for the renderer's cost. It draws the
// first geometry of a scene with plain OpenGL calls (no scene graph, no caches, no sorting), with
// the program the geometry's state set names (or the default one), its uniforms, textures and
// face culling, from the same home view as hes-view, and prints frame_ms_mean and
// frame_ms_median last. Compare it with `hes-view FILE --offscreen WxH --frames FRAMES` run on
// the same machine at the same time.

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

#include "render/EglSurfacelessContext.h"
#include "render/FramebufferTarget.h"
#include "render/ShaderLibrary.h"
#include "render/ViewCamera.h"
#include "sg/io/Registry.h"
#include "sg/visitors/ComputeBoundsVisitor.h"
#include "sg/visitors/GeometryInstances.h"

namespace {

GLuint compile(GLenum stage, const std::string& source) {
  const GLuint id = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(id, 1, &text, nullptr);
  glCompileShader(id);
  GLint ok = 0;
  glGetShaderiv(id, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(id, sizeof(log), nullptr, log);
    std::cerr << "hes-gl-baseline: shader: " << log << "\n";
    std::exit(1);
  }
  return id;
}

std::string load(const hes::render::ShaderLibrary& library, const std::string& name) {
  std::string error;
  auto source = library.load(name, error);
  if (!source) {
    std::cerr << "hes-gl-baseline: " << error << "\n";
    std::exit(1);
  }
  return *source;
}

template <class T>
void attribute(GLuint location, const std::vector<T>& values, GLint components) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(T)), values.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::cerr << "usage: hes-gl-baseline FILE WxH FRAMES [OUTPUT.png]\n";
    return 2;
  }
  int width = 0, height = 0;
  if (std::sscanf(argv[2], "%dx%d", &width, &height) != 2 || width < 1 || height < 1) return 2;
  const int frames = std::max(1, std::atoi(argv[3]));
  sg::NodeResult read = sg::Registry::instance().readNode(argv[1]);
  if (!read.ok()) {
    std::cerr << "hes-gl-baseline: " << read.message() << "\n";
    return 1;
  }
  const auto instances = sg::collectGeometryInstances(*read.object());
  if (instances.empty()) return 1;
  const sg::Geometry& g = *instances.front().geometry;

  auto context = hes::render::EglSurfacelessContext::create();
  if (auto* why = std::get_if<std::string>(&context)) {
    std::cerr << "hes-gl-baseline: " << *why << "\n";
    return 1;
  }
  auto target = hes::render::FramebufferTarget::create(width, height);
  if (auto* why = std::get_if<std::string>(&target)) {
    std::cerr << "hes-gl-baseline: " << *why << "\n";
    return 1;
  }
  std::get<0>(target)->bind();

  hes::render::ShaderLibrary library;
  std::string vertexName = "default.vert", fragmentName = "default.frag";
  const sg::StateSet* state = g.stateSet.get();
  if (state && !state->program.empty()) {
    for (const sg::Shader& s : state->program.shaders) {
      if (!library.find(s.name)) continue;  // as the renderer: fall back to the default
      if (s.stage == sg::ShaderStage::Vertex) vertexName = s.name;
      if (s.stage == sg::ShaderStage::Fragment) fragmentName = s.name;
    }
    if (!library.find(vertexName) || !library.find(fragmentName))
      vertexName = "default.vert", fragmentName = "default.frag";
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, load(library, vertexName)));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, load(library, fragmentName)));
  glLinkProgram(program);
  glUseProgram(program);

  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  int mask = 1;
  attribute(0, g.vertices, 3);
  if (g.normals.size() == g.vertices.size()) attribute(1, g.normals, 3), mask |= 2;
  if (!g.texCoords.empty() && g.texCoords[0].size() == g.vertices.size())
    attribute(2, g.texCoords[0], 2), mask |= 4;
  if (g.tangents.size() == g.vertices.size()) attribute(3, g.tangents, 4), mask |= 8;
  glVertexAttrib4f(4, 1, 1, 1, 1);
  std::vector<std::uint32_t> indices;
  for (const sg::PrimitiveSet& set : g.primitives)
    sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      indices.insert(indices.end(), {a, b, c});
    });
  GLuint ibo = 0;
  glGenBuffers(1, &ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * 4), indices.data(),
               GL_STATIC_DRAW);

  int textureMask = 0;
  if (state) {
    for (const auto& [unit, texture] : state->textures) {
      const sg::Image* image = texture.image.get();
      if (!image || image->empty() || image->pixelType != sg::PixelType::UInt8) continue;
      static constexpr GLenum kFormats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
      GLuint id = 0;
      glGenTextures(1, &id);
      glActiveTexture(GL_TEXTURE0 + unit);
      glBindTexture(GL_TEXTURE_2D, id);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      std::vector<std::uint8_t> flipped(image->data.size());
      for (int y = 0; y < image->height; ++y)
        std::memcpy(flipped.data() + std::size_t(image->height - 1 - y) * image->rowBytes(),
                    image->data.data() + std::size_t(y) * image->rowBytes(), image->rowBytes());
      glTexImage2D(GL_TEXTURE_2D, 0, GLint(kFormats[image->channels - 1]), image->width,
                   image->height, 0, kFormats[image->channels - 1], GL_UNSIGNED_BYTE,
                   flipped.data());
      glGenerateMipmap(GL_TEXTURE_2D);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      textureMask |= 1 << unit;
    }
    for (const sg::Uniform& u : state->uniforms) {
      const GLint l = glGetUniformLocation(program, u.name.c_str());
      if (const auto* i = std::get_if<int>(&u.value)) glUniform1i(l, *i);
      if (const auto* f = std::get_if<float>(&u.value)) glUniform1f(l, *f);
      if (const auto* v = std::get_if<glm::vec3>(&u.value)) glUniform3fv(l, 1, glm::value_ptr(*v));
    }
  }

  const sg::BoundingBox bound = sg::computeBound(*read.object());
  hes::render::ViewCamera camera;
  camera.home(bound, double(width) / height);
  const glm::dmat4 modelView = camera.viewMatrix * instances.front().matrix;
  const glm::mat4 mv(modelView), projection(camera.projectionMatrix(double(width) / height));
  const glm::mat3 normal(glm::transpose(glm::inverse(glm::dmat3(modelView))));
  glUniformMatrix4fv(glGetUniformLocation(program, "hes_ModelViewMatrix"), 1, GL_FALSE,
                     glm::value_ptr(mv));
  glUniformMatrix4fv(glGetUniformLocation(program, "hes_ModelMatrix"), 1, GL_FALSE,
                     glm::value_ptr(glm::mat4(instances.front().matrix)));
  glUniformMatrix4fv(glGetUniformLocation(program, "hes_ViewMatrix"), 1, GL_FALSE,
                     glm::value_ptr(glm::mat4(camera.viewMatrix)));
  glUniformMatrix4fv(glGetUniformLocation(program, "hes_ProjectionMatrix"), 1, GL_FALSE,
                     glm::value_ptr(projection));
  glUniformMatrix4fv(glGetUniformLocation(program, "hes_ModelViewProjectionMatrix"), 1, GL_FALSE,
                     glm::value_ptr(projection * mv));
  glUniformMatrix3fv(glGetUniformLocation(program, "hes_NormalMatrix"), 1, GL_FALSE,
                     glm::value_ptr(normal));
  glUniform1i(glGetUniformLocation(program, "hes_AttributeMask"), mask);
  glUniform1i(glGetUniformLocation(program, "hes_TextureMask"), textureMask);
  glUniform3fv(glGetUniformLocation(program, "hes_SceneCenter"), 1,
               glm::value_ptr(glm::vec3(bound.center())));
  glUniform1f(glGetUniformLocation(program, "hes_SceneRadius"), float(bound.radius()));
  glUniform2f(glGetUniformLocation(program, "hes_ViewportSize"), float(width), float(height));
  // hes-view's defaults: the specular term and the normal map on (as Renderer's settings).
  glUniform1i(glGetUniformLocation(program, "hes_SpecularEnabled"), 1);
  glUniform1i(glGetUniformLocation(program, "hes_NormalMapEnabled"), 1);

  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  // The state set's face culling, as the renderer applies it (the liver's: back faces).
  if (state && state->faceCulling && *state->faceCulling != sg::FaceCulling::Off) {
    glEnable(GL_CULL_FACE);
    glCullFace(*state->faceCulling == sg::FaceCulling::Back    ? GL_BACK
               : *state->faceCulling == sg::FaceCulling::Front ? GL_FRONT
                                                               : GL_FRONT_AND_BACK);
  }
  glClearColor(camera.clearColor.r, camera.clearColor.g, camera.clearColor.b, 1.0f);
  std::vector<double> ms;
  for (int i = 0; i <= frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);
    glFinish();
    const double t =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (i > 0) ms.push_back(t);  // the first frame compiles and uploads, as in hes-view
  }
  if (argc == 5) {
    auto written = sg::Registry::instance().writeImage(*std::get<0>(target)->readImage(), argv[4]);
    if (!written.ok()) std::cerr << "hes-gl-baseline: " << written.message() << "\n";
  }
  std::sort(ms.begin(), ms.end());
  const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / double(ms.size());
  const double median =
      ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);
  std::printf("program: %s %s\ntriangles: %zu\nframe_ms_mean: %.3f\nframe_ms_median: %.3f\n",
              vertexName.c_str(), fragmentName.c_str(), indices.size() / 3, mean, median);
  return 0;
}
