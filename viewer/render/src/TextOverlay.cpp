#include "render/TextOverlay.h"

#include <epoxy/gl.h>

#include <cmath>
#include <cstdlib>

#include "GlyphAtlas.h"
#include "SavedGlState.h"

namespace hes::render {
namespace {

// Positions in framebuffer pixels (y down) to clip space; colour times the atlas' coverage.
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 colour;
uniform vec2 screenSize;
out vec2 vUv;
out vec4 vColour;
void main() {
  vUv = uv;
  vColour = colour;
  gl_Position = vec4(position.x / screenSize.x * 2.0 - 1.0, 1.0 - position.y / screenSize.y * 2.0,
                     0.0, 1.0);
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
uniform sampler2D atlas;
in vec2 vUv;
in vec4 vColour;
out vec4 fragColour;
void main() {
  fragColour = vec4(vColour.rgb, vColour.a * texture(atlas, vUv).r);
}
)";

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::size_t(std::max(length, 0)), '\0');
  if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n'))
    log.pop_back();
  return log;
}

GLuint compile(GLenum stage, const char* source, std::string& error) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  error = std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
          " shader does not compile: " + shaderLog(shader);
  glDeleteShader(shader);
  return 0;
}

GLuint buildProgram(std::string& error) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, kVertexShader, error);
  if (!vertex) return 0;
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, kFragmentShader, error);
  if (!fragment) {
    glDeleteShader(vertex);
    return 0;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    error = "the program does not link";
    glDeleteProgram(program);
    return 0;
  }
  return program;
}

std::string chooseFont(std::string fontFile) {
  if (!fontFile.empty()) return fontFile;
  if (const char* env = std::getenv("HES_FONT"); env && *env) return env;
  return TextOverlay::kDefaultFontFile;
}

}  // namespace

std::variant<std::unique_ptr<TextOverlay>, std::string> TextOverlay::create(int pixelSize,
                                                                            std::string fontFile) {
  fontFile = chooseFont(std::move(fontFile));
  auto rasterized = GlyphAtlas::rasterize(fontFile, pixelSize);
  if (auto* why = std::get_if<std::string>(&rasterized)) return std::move(*why);
  std::unique_ptr<TextOverlay> out(new TextOverlay());
  out->atlas_ = std::make_unique<GlyphAtlas>(std::move(std::get<GlyphAtlas>(rasterized)));
  out->pixelSize_ = pixelSize;
  out->fontFile_ = std::move(fontFile);
  const GlyphAtlas& atlas = *out->atlas_;

  GLint maxTexture = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  if (atlas.width() > maxTexture || atlas.height() > maxTexture)
    return "a glyph atlas of " + std::to_string(atlas.width()) + "x" +
           std::to_string(atlas.height()) + " is larger than this GL allows (" +
           std::to_string(maxTexture) + ")";
  std::string error;
  out->program_ = buildProgram(error);
  if (!out->program_) return "text overlay: " + error;
  out->screenSizeLocation_ = glGetUniformLocation(out->program_, "screenSize");

  const SavedGlState saved;
  glUseProgram(out->program_);
  glUniform1i(glGetUniformLocation(out->program_, "atlas"), 0);

  glGenTextures(1, &out->texture_);
  glBindTexture(GL_TEXTURE_2D, out->texture_);
  GLint alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width(), atlas.height(), 0, GL_RED, GL_UNSIGNED_BYTE,
               atlas.pixels().data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  // Glyphs land on whole pixels at their rasterized size: nearest sampling keeps them crisp.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);

  glGenVertexArrays(1, &out->vertexArray_);
  glGenBuffers(1, &out->buffer_);
  glBindVertexArray(out->vertexArray_);
  glBindBuffer(GL_ARRAY_BUFFER, out->buffer_);
  const GLsizei stride = 8 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(2 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(4 * sizeof(float)));
  return out;
}

TextOverlay::~TextOverlay() {
  if (buffer_) glDeleteBuffers(1, &buffer_);
  if (vertexArray_) glDeleteVertexArrays(1, &vertexArray_);
  if (texture_) glDeleteTextures(1, &texture_);
  if (program_) glDeleteProgram(program_);
}

void TextOverlay::begin(glm::ivec2 framebufferSize) {
  framebufferSize_ = framebufferSize;
  vertices_.clear();
}

void TextOverlay::addQuad(glm::vec2 topLeft, glm::vec2 size, glm::vec2 uvTopLeft, glm::vec2 uvSize,
                          glm::vec4 colour) {
  const glm::vec2 corners[6] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
  for (const glm::vec2& c : corners) {
    const glm::vec2 p = topLeft + c * size;
    const glm::vec2 uv = uvTopLeft + c * uvSize;
    vertices_.insert(vertices_.end(),
                     {p.x, p.y, uv.x, uv.y, colour.r, colour.g, colour.b, colour.a});
  }
}

void TextOverlay::addText(glm::vec2 topLeft, std::string_view text, glm::vec4 colour) {
  const glm::vec2 origin = glm::round(topLeft);
  const glm::vec2 texel = 1.0f / glm::vec2(atlas_->width(), atlas_->height());
  atlas_->layout(text, [&](const PlacedGlyph& placed) {
    const glm::vec2 size(placed.glyph->size);
    addQuad(origin + glm::vec2(placed.topLeft), size,
            glm::vec2(placed.glyph->atlasPosition) * texel, size * texel, colour);
  });
}

void TextOverlay::addRect(const ScreenBox& box, glm::vec4 colour) {
  const glm::vec2 texel = 1.0f / glm::vec2(atlas_->width(), atlas_->height());
  // Every corner samples the middle of the atlas' solid block.
  addQuad(glm::round(box.topLeft), glm::round(box.size),
          (glm::vec2(atlas_->solidTexel()) + 0.5f) * texel, glm::vec2(0.0f), colour);
}

float TextOverlay::padding(const PanelStyle& style) const {
  return std::max(0.0f, std::round(style.padding.value_or(float(pixelSize_) / 3.0f)));
}

glm::vec2 TextOverlay::panelSize(const std::vector<std::string>& lines,
                                 const PanelStyle& style) const {
  glm::vec2 text(0.0f);
  for (const std::string& line : lines) {
    const glm::vec2 m = measure(line);
    text = {std::max(text.x, m.x), text.y + m.y};
  }
  return text + 2.0f * padding(style);
}

ScreenBox TextOverlay::addPanel(glm::vec2 topLeft, const std::vector<std::string>& lines,
                                const PanelStyle& style) {
  const ScreenBox box{glm::round(topLeft), panelSize(lines, style)};
  addRect(box, style.background);
  glm::vec2 pen = box.topLeft + padding(style);
  for (const std::string& line : lines) {
    addText(pen, line, style.text);
    pen.y += measure(line).y;
  }
  return box;
}

glm::vec2 TextOverlay::measure(std::string_view text) const {
  return glm::vec2(atlas_->measure(text));
}

float TextOverlay::lineHeight() const {
  return float(atlas_->lineHeight());
}

void TextOverlay::draw() {
  if (vertices_.empty() || framebufferSize_.x <= 0 || framebufferSize_.y <= 0) {
    vertices_.clear();
    return;
  }
  const SavedGlState saved;
  glViewport(0, 0, framebufferSize_.x, framebufferSize_.y);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_BLEND);
  glBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
  // Destination alpha stays opaque where it was, so a read-back or a composited window agrees.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  glUseProgram(program_);
  glUniform2f(screenSizeLocation_, float(framebufferSize_.x), float(framebufferSize_.y));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glBindSampler(0, 0);  // the renderer's sampler objects would override the atlas' filtering
  glBindVertexArray(vertexArray_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices_.size() * sizeof(float)), vertices_.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices_.size() / 8));
  vertices_.clear();
}

}  // namespace hes::render
