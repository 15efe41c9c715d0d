#include "OsgtStateSetWriter.h"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "OsgtNames.h"

namespace hes::osgt {

namespace {

// OpenSceneGraph's split: one string per line, no empty string for a final newline.
std::vector<std::string_view> sourceLines(std::string_view source) {
  std::vector<std::string_view> lines;
  while (!source.empty()) {
    const std::size_t end = source.find('\n');
    lines.push_back(source.substr(0, end));
    if (end == std::string_view::npos) break;
    source.remove_prefix(end + 1);
  }
  return lines;
}

struct UniformData {
  UniformKind kind = UniformKind::Float;
  std::vector<float> floats;
  std::vector<int> ints;
};

UniformData uniformData(const sg::UniformValue& value) {
  UniformData data;
  std::visit(
      [&data](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          data.kind = UniformKind::Bool;
          data.ints = {v ? 1 : 0};
        } else if constexpr (std::is_same_v<T, int>) {
          data.kind = UniformKind::Int;
          data.ints = {v};
        } else if constexpr (std::is_same_v<T, float>) {
          data.kind = UniformKind::Float;
          data.floats = {v};
        } else {
          if constexpr (std::is_same_v<T, glm::vec2>) data.kind = UniformKind::Vec2;
          if constexpr (std::is_same_v<T, glm::vec3>) data.kind = UniformKind::Vec3;
          if constexpr (std::is_same_v<T, glm::vec4>) data.kind = UniformKind::Vec4;
          if constexpr (std::is_same_v<T, glm::mat3>) data.kind = UniformKind::Mat3;
          if constexpr (std::is_same_v<T, glm::mat4>) data.kind = UniformKind::Mat4;
          // Column after column, as OpenGL takes them and OpenSceneGraph writes them.
          const float* p = glm::value_ptr(v);
          data.floats.assign(p, p + sizeof(T) / sizeof(float));
        }
      },
      value);
  return data;
}

}  // namespace

void OsgtStateSetWriter::write(const sg::StateSet& stateSet) {
  out_.open("StateSet TRUE");
  out_.open("osg::StateSet");
  if (const std::uint32_t id = state_.idOf(&stateSet)) {
    out_.begin().word("UniqueID").number(id).end();
  } else {
    out_.begin().word("UniqueID").number(state_.assignId(&stateSet)).end();
    const bool culling = stateSet.faceCulling.has_value();
    const bool cullFace = culling && *stateSet.faceCulling != sg::FaceCulling::Off;
    if (culling) {
      out_.begin().word("ModeList").number(1).openHere();
      out_.line(cullFace ? "GL_CULL_FACE ON" : "GL_CULL_FACE OFF");
      out_.close();
    }
    const int attributes = (stateSet.program.empty() ? 0 : 1) + (cullFace ? 1 : 0);
    if (attributes > 0) {
      out_.begin().word("AttributeList").number(attributes).openHere();
      if (!stateSet.program.empty()) writeProgram(stateSet.program);
      if (cullFace) writeCullFace(*stateSet.faceCulling);
      out_.close();
    }
    if (!stateSet.textures.empty()) writeTextures(stateSet);
    if (!stateSet.uniforms.empty()) {
      out_.begin().word("UniformList").number(std::int64_t(stateSet.uniforms.size())).openHere();
      for (const auto& uniform : stateSet.uniforms)
        writeUniform(uniform);
      out_.close();
    }
  }
  out_.close();
  out_.close();
}

void OsgtStateSetWriter::writeCullFace(sg::FaceCulling faces) {
  out_.open("osg::CullFace");
  out_.begin().word("UniqueID").number(out_.nextId()).end();
  // BACK is the default, which OpenSceneGraph does not write.
  if (faces != sg::FaceCulling::Back) out_.begin().word("Mode").word(cullFaceModeName(faces)).end();
  out_.close();
  out_.line("Value OFF");
}

void OsgtStateSetWriter::writeProgram(const sg::Program& program) {
  out_.open("osg::Program");
  out_.begin().word("UniqueID").number(out_.nextId()).end();
  if (!program.name.empty()) out_.begin().word("Name").quoted(program.name).end();
  out_.begin().word("Shaders").number(std::int64_t(program.shaders.size())).openHere();
  for (const auto& shader : program.shaders) {
    out_.open("osg::Shader");
    out_.begin().word("UniqueID").number(out_.nextId()).end();
    if (!shader.name.empty()) out_.begin().word("Name").quoted(shader.name).end();
    out_.begin().word("Type").word(shaderStageName(shader.stage)).end();
    const std::vector<std::string_view> lines = sourceLines(shader.source);
    if (!lines.empty()) {
      out_.begin().word("ShaderSource").number(std::int64_t(lines.size())).openHere();
      for (std::string_view line : lines)
        out_.begin().quoted(line).end();
      out_.close();
    }
    out_.close();
  }
  out_.close();
  out_.close();
  // The override flags of the attribute; OpenSceneGraph writes OFF when there are none.
  out_.line("Value OFF");
}

void OsgtStateSetWriter::writeTextures(const sg::StateSet& stateSet) {
  const unsigned units = stateSet.textures.rbegin()->first + 1;
  out_.begin().word("TextureModeList").number(std::int64_t(units)).openHere();
  for (unsigned unit = 0; unit < units; ++unit) {
    if (stateSet.textures.count(unit)) {
      out_.open("Data 1");
      out_.line("GL_TEXTURE_2D ON");
      out_.close();
    } else {
      out_.line("Data 0");
    }
  }
  out_.close();
  out_.begin().word("TextureAttributeList").number(std::int64_t(units)).openHere();
  for (unsigned unit = 0; unit < units; ++unit) {
    auto it = stateSet.textures.find(unit);
    if (it == stateSet.textures.end()) {
      out_.line("Data 0");
      continue;
    }
    out_.open("Data 1");
    writeTexture(it->second);
    out_.line("Value OFF");
    out_.close();
  }
  out_.close();
}

void OsgtStateSetWriter::writeTexture(const sg::Texture& texture) {
  out_.open("osg::Texture2D");
  out_.begin().word("UniqueID").number(out_.nextId()).end();
  out_.begin().word("WRAP_S").word(wrapName(texture.wrapS)).end();
  out_.begin().word("WRAP_T").word(wrapName(texture.wrapT)).end();
  out_.begin().word("WRAP_R").word(wrapName(texture.wrapR)).end();
  out_.begin().word("MIN_FILTER").word(filterName(texture.minFilter)).end();
  out_.begin().word("MAG_FILTER").word(filterName(texture.magFilter)).end();
  if (texture.image) writeImage(*texture.image);
  out_.close();
}

void OsgtStateSetWriter::writeImage(const sg::Image& image) {
  if (image.fileName.empty()) {
    if (!image.empty())
      state_.warnings.push_back(sg::Diagnostic::inFile(
          "", "a texture image has pixels but no file name; it is neither saved nor referenced"));
    return;
  }
  // An image block holds its properties directly, without a class name before its brace.
  out_.open("Image TRUE");
  out_.line("ClassName osg::Image");
  if (const std::uint32_t id = state_.idOf(&image)) {
    out_.begin().word("UniqueID").number(id).end();
  } else {
    out_.begin().word("UniqueID").number(state_.assignId(&image)).end();
    out_.begin().word("FileName").quoted(image.fileName).end();
    // Hint EXTERNAL_FILE, stored as IMAGE_EXTERNAL: OpenSceneGraph loads the file by its name.
    out_.line("WriteHint 2 2");
    if (state_.writeImages && !image.empty()) state_.images.push_back(&image);
  }
  out_.close();
}

void OsgtStateSetWriter::writeUniform(const sg::Uniform& uniform) {
  const UniformData data = uniformData(uniform.value);
  for (float f : data.floats)
    if (!std::isfinite(f))
      throw OsgtWriteError("uniform '" + uniform.name + "' is not a finite number");
  out_.open("osg::Uniform");
  out_.begin().word("UniqueID").number(out_.nextId()).end();
  out_.begin().word("Name").quoted(uniform.name).end();
  out_.begin().word("Type").word(uniformTypeName(data.kind)).end();
  out_.line("NumElements 1");
  const bool integer = data.floats.empty();
  const std::size_t count = integer ? data.ints.size() : data.floats.size();
  out_.begin().word("Elements TRUE ArrayID").number(out_.nextArrayId());
  out_.word(integer ? "IntArray" : "FloatArray").number(std::int64_t(count)).openHere();
  out_.begin();
  if (integer)
    for (int v : data.ints)
      out_.number(v);
  else
    for (float v : data.floats)
      out_.number(v);
  out_.end();
  out_.close();
  out_.close();
  out_.line("Value OFF");
}

}  // namespace hes::osgt
