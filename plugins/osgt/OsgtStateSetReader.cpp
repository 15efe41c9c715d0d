#include "OsgtStateSetReader.h"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <system_error>

namespace hes::osgt {

namespace {

bool atClose(OsgtReadContext& context) {
  return context.tokens.peek().kind == OsgtToken::Kind::Close;
}

// Fails at the end of the file inside an object instead of looping on it.
void checkNotEnd(OsgtReadContext& context, const OsgtToken& token, const OsgtToken& opener) {
  if (token.kind == OsgtToken::Kind::End)
    context.fail(token, "unbalanced braces: the file ends inside " + opener.describe() +
                            " begun at line " + std::to_string(opener.line));
}

}  // namespace

sg::ref_ptr<sg::StateSet> OsgtStateSetReader::readStateSetObject() {
  OsgtObjectHeader header = context_.beginObject("StateSet");
  sg::ref_ptr<sg::StateSet> stateSet;
  if (context_.reuse(header, stateSet)) return stateSet;
  if (classOf(header.className()) != OsgtClass::StateSet) {
    context_.skipUnknownObject(header, "StateSet");
    return nullptr;
  }
  stateSet = sg::StateSet::create();
  Culling culling;
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    checkNotEnd(context_, token, header.classToken);
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
    } else if (token.isWord("ModeList")) {
      readModeList(culling);
    } else if (token.isWord("AttributeList")) {
      readAttributeList(*stateSet, culling);
    } else if (token.isWord("TextureAttributeList")) {
      readTextureAttributeList(*stateSet);
    } else if (token.isWord("UniformList")) {
      readUniformList(*stateSet);
    } else if (token.kind == OsgtToken::Kind::Word) {
      context_.skipFieldValue();  // render bins, texture modes: nothing in sg::StateSet holds them
    }
  }
  // The mode switches culling; the attribute, which alone does nothing, says which faces.
  if (culling.enabled)
    stateSet->faceCulling =
        *culling.enabled ? culling.faces.value_or(sg::FaceCulling::Back) : sg::FaceCulling::Off;
  context_.define(header, stateSet);
  return stateSet;
}

void OsgtStateSetReader::skipAttributeValue() {
  if (context_.tokens.peek().isWord("Value")) {
    context_.tokens.next();
    context_.expectWord("the value of an attribute");
  }
}

void OsgtStateSetReader::readModeList(Culling& culling) {
  const std::uint32_t count = context_.readCount("ModeList", 4);
  if (!context_.openListAfterCount(count, "for ModeList")) return;
  while (!atClose(context_)) {
    const OsgtToken mode = context_.expectWord("a mode of ModeList");
    const OsgtToken value = context_.expectWord("the value of " + std::string(mode.word));
    if (mode.word != "GL_CULL_FACE") continue;  // lighting, blending, ...: not held by HES
    // OFF or ON, with OVERRIDE, PROTECTED or INHERIT joined by '|' (osg::StateAttribute::Values).
    bool on = false, off = false, inherit = false, unknown = false;
    std::string_view rest = value.word;
    while (!rest.empty()) {
      const std::size_t bar = rest.find('|');
      const std::string_view flag = rest.substr(0, bar);
      if (flag == "ON")
        on = true;
      else if (flag == "OFF")
        off = true;
      else if (flag == "INHERIT")
        inherit = true;
      else if (flag != "OVERRIDE" && flag != "PROTECTED")
        unknown = true;
      rest = bar == std::string_view::npos ? std::string_view() : rest.substr(bar + 1);
    }
    if (unknown || on == off) {
      if (!inherit)
        context_.warn(value, "GL_CULL_FACE value " + value.describe() + " not understood; ignored");
      continue;
    }
    if (!inherit) culling.enabled = on;
  }
  context_.tokens.next();
}

std::shared_ptr<const sg::FaceCulling> OsgtStateSetReader::readCullFace(
    const OsgtObjectHeader& header) {
  std::shared_ptr<const sg::FaceCulling> reused;
  if (context_.reuse(header, reused)) return reused;
  auto faces = std::make_shared<sg::FaceCulling>(sg::FaceCulling::Back);  // OSG's default
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    checkNotEnd(context_, token, header.classToken);
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
    } else if (token.isWord("Mode")) {
      const OsgtToken value = context_.expectWord("Mode");
      if (auto mode = cullFaceModeOf(value.word))
        *faces = *mode;
      else
        context_.warn(value, "unknown CullFace mode " + value.describe() + "; BACK used");
    } else if (token.kind == OsgtToken::Kind::Word) {
      context_.skipFieldValue();
    }
  }
  context_.define(header, std::shared_ptr<const sg::FaceCulling>(faces));
  return faces;
}

void OsgtStateSetReader::readAttributeList(sg::StateSet& stateSet, Culling& culling) {
  const std::uint32_t count = context_.readCount("AttributeList");
  if (!context_.openListAfterCount(count, "for AttributeList")) return;
  while (!atClose(context_)) {
    OsgtObjectHeader header = context_.beginObject("an attribute");
    const OsgtClass cls = classOf(header.className());
    if (cls == OsgtClass::Program) {
      if (auto program = readProgram(header)) stateSet.program = *program;
    } else if (cls == OsgtClass::Viewport) {
      readViewportObject(header);
    } else if (cls == OsgtClass::CullFace) {
      if (auto faces = readCullFace(header)) culling.faces = *faces;
    } else {
      std::shared_ptr<const sg::Program> ignored;
      if (!context_.reuse(header, ignored)) context_.skipUnknownObject(header, "AttributeList");
    }
    skipAttributeValue();
  }
  context_.tokens.next();
}

void OsgtStateSetReader::readTextureAttributeList(sg::StateSet& stateSet) {
  const std::uint32_t units = context_.readCount("TextureAttributeList");
  if (!context_.openListAfterCount(units, "for TextureAttributeList")) return;
  unsigned unit = 0;
  while (!atClose(context_)) {
    OsgtToken data = context_.expectWord("Data");
    if (data.word != "Data")
      context_.fail(data, "expected Data in TextureAttributeList, found " + data.describe());
    const std::uint32_t count = context_.readCount("a texture unit");
    if (context_.openListAfterCount(count, "for a texture unit")) {
      while (!atClose(context_)) {
        OsgtObjectHeader header = context_.beginObject("a texture attribute");
        if (classOf(header.className()) == OsgtClass::Texture2D) {
          if (auto texture = readTexture2D(header)) stateSet.textures[unit] = *texture;
        } else {
          std::shared_ptr<const sg::Texture> ignored;
          if (!context_.reuse(header, ignored))
            context_.skipUnknownObject(header, "TextureAttributeList");
        }
        skipAttributeValue();
      }
      context_.tokens.next();
    }
    ++unit;
  }
  context_.tokens.next();
}

void OsgtStateSetReader::readUniformList(sg::StateSet& stateSet) {
  const std::uint32_t count = context_.readCount("UniformList");
  if (!context_.openListAfterCount(count, "for UniformList")) return;
  while (!atClose(context_)) {
    if (auto uniform = readUniform()) stateSet.setUniform(uniform->name, uniform->value);
    skipAttributeValue();
  }
  context_.tokens.next();
}

std::shared_ptr<const sg::Program> OsgtStateSetReader::readProgram(const OsgtObjectHeader& header) {
  std::shared_ptr<const sg::Program> reused;
  if (context_.reuse(header, reused)) return reused;
  auto program = std::make_shared<sg::Program>();
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    checkNotEnd(context_, token, header.classToken);
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
    } else if (token.isWord("Name")) {
      program->name = context_.readString("Name");
    } else if (token.isWord("Shaders")) {
      const std::uint32_t count = context_.readCount("Shaders");
      if (context_.openListAfterCount(count, "for Shaders")) {
        while (!atClose(context_))
          if (auto shader = readShader()) program->shaders.push_back(*shader);
        context_.tokens.next();
      }
    } else if (token.kind == OsgtToken::Kind::Word) {
      context_.skipFieldValue();
    }
  }
  context_.define(header, std::shared_ptr<const sg::Program>(program));
  return program;
}

std::shared_ptr<const sg::Shader> OsgtStateSetReader::readShader() {
  OsgtObjectHeader header = context_.beginObject("a shader");
  std::shared_ptr<const sg::Shader> reused;
  if (context_.reuse(header, reused)) return reused;
  if (classOf(header.className()) != OsgtClass::Shader) {
    context_.skipUnknownObject(header, "Shaders");
    return nullptr;
  }
  auto shader = std::make_shared<sg::Shader>();
  std::optional<OsgtToken> typeToken;
  bool typeKnown = false;
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    checkNotEnd(context_, token, header.classToken);
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
    } else if (token.isWord("Name")) {
      shader->name = context_.readString("Name");
    } else if (token.isWord("Type")) {
      typeToken = context_.expectWord("Type");
      if (auto stage = shaderStageOf(typeToken->word)) {
        shader->stage = *stage;
        typeKnown = true;
      }
    } else if (token.isWord("ShaderSource")) {
      // One quoted string a line; OpenSceneGraph ends every line with a newline when it joins.
      const std::uint32_t lines = context_.readCount("ShaderSource", 3);
      if (context_.openListAfterCount(lines, "for ShaderSource")) {
        while (!atClose(context_)) {
          shader->source += context_.readString("a line of ShaderSource");
          shader->source += '\n';
        }
        context_.tokens.next();
      }
    } else if (token.kind == OsgtToken::Kind::Word) {
      context_.skipFieldValue();
    }
  }
  if (!typeKnown) {
    context_.warn(
        typeToken ? *typeToken : header.classToken,
        "shader of unknown type " + (typeToken ? typeToken->describe() : "(none)") + " skipped");
    context_.define(header, std::shared_ptr<const sg::Shader>());
    return nullptr;
  }
  context_.define(header, std::shared_ptr<const sg::Shader>(shader));
  return shader;
}

std::shared_ptr<const sg::Texture> OsgtStateSetReader::readTexture2D(
    const OsgtObjectHeader& header) {
  std::shared_ptr<const sg::Texture> reused;
  if (context_.reuse(header, reused)) return reused;
  auto texture = std::make_shared<sg::Texture>();
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    checkNotEnd(context_, token, header.classToken);
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
      continue;
    }
    if (token.kind != OsgtToken::Kind::Word) continue;
    const std::string_view field = token.word;
    if (field == "WRAP_S" || field == "WRAP_T" || field == "WRAP_R") {
      OsgtToken value = context_.expectWord(field);
      if (auto wrap = wrapOf(value.word))
        (field == "WRAP_S"   ? texture->wrapS
         : field == "WRAP_T" ? texture->wrapT
                             : texture->wrapR) = *wrap;
      else
        context_.warn(value, "unknown wrap mode " + value.describe() + " ignored");
    } else if (field == "MIN_FILTER" || field == "MAG_FILTER") {
      OsgtToken value = context_.expectWord(field);
      if (auto filter = filterOf(value.word))
        (field == "MIN_FILTER" ? texture->minFilter : texture->magFilter) = *filter;
      else
        context_.warn(value, "unknown filter " + value.describe() + " ignored");
    } else if (field == "Image") {
      texture->image = readImage(token);
    } else {
      context_.skipFieldValue();
    }
  }
  context_.define(header, std::shared_ptr<const sg::Texture>(texture));
  return texture;
}

sg::ref_ptr<sg::Image> OsgtStateSetReader::readImage(const OsgtToken& field) {
  // Unlike other objects an image block starts with its properties: ClassName, UniqueID, ...
  if (!context_.openOptionalObject("Image")) return nullptr;
  OsgtObjectHeader header;
  header.classToken = field;
  auto image = sg::Image::create();
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    checkNotEnd(context_, token, field);
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
    } else if (token.isWord("UniqueID") && !header.id) {
      header.id = context_.readUInt32("UniqueID");
      sg::ref_ptr<sg::Image> reused;
      if (context_.reuse(header, reused)) return reused;
    } else if (token.isWord("FileName")) {
      image->fileName = context_.readString("FileName");
    } else if (token.kind == OsgtToken::Kind::Word) {
      context_.skipFieldValue();  // ClassName, WriteHint, inline pixel data
    }
  }
  loadPixels(image, field);
  context_.define(header, image);
  return image;
}

void OsgtStateSetReader::loadPixels(const sg::ref_ptr<sg::Image>& image, const OsgtToken& at) {
  if (!context_.loadImages || image->fileName.empty()) return;
  std::filesystem::path path(image->fileName);
  if (path.is_relative()) path = context_.folder / path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    context_.warn(
        at, "image file " + path.string() + " not found; the texture keeps only its file name");
    return;
  }
  // Decoded on another thread while the rest of the file is parsed; the image object is the
  // one the scene refers to, and it gets its pixels before readOsgt() returns.
  context_.loadImageLater(image, std::move(path), at);
}

std::shared_ptr<const std::vector<double>> OsgtStateSetReader::readUniformElements() {
  if (!context_.readBool("Elements")) return nullptr;
  OsgtToken arrayId = context_.expectWord("ArrayID");
  if (arrayId.word != "ArrayID")
    context_.fail(arrayId, "expected ArrayID in Elements, found " + arrayId.describe());
  const std::uint32_t id = context_.readUInt32("ArrayID");
  if (auto it = context_.uniformArrays.find(id); it != context_.uniformArrays.end())
    return it->second;
  OsgtToken typeToken = context_.expectWord("the type of a uniform's array");
  const std::optional<ArrayType> type = uniformArrayTypeOf(typeToken.word);
  if (!type) context_.fail(typeToken, "unsupported uniform array " + typeToken.describe());
  const std::uint32_t count = context_.readCount(typeToken.word);
  context_.expectOpen("for the elements of " + std::string(typeToken.word));
  auto values = std::make_shared<std::vector<double>>();
  values->reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    if (atClose(context_))
      context_.fail(context_.tokens.peek(), std::string(typeToken.word) + " declares " +
                                                std::to_string(count) + " elements but has " +
                                                std::to_string(i));
    values->push_back(context_.readDouble(typeToken.word));
  }
  OsgtToken close = context_.tokens.next();
  if (close.kind != OsgtToken::Kind::Close)
    context_.fail(close, std::string(typeToken.word) + " has more than the " +
                             std::to_string(count) + " elements it declares");
  context_.uniformArrays.emplace(id, values);
  return values;
}

std::shared_ptr<const sg::Uniform> OsgtStateSetReader::readUniform() {
  OsgtObjectHeader header = context_.beginObject("a uniform");
  std::shared_ptr<const sg::Uniform> reused;
  if (context_.reuse(header, reused)) return reused;
  if (classOf(header.className()) != OsgtClass::Uniform) {
    context_.skipUnknownObject(header, "UniformList");
    return nullptr;
  }
  std::string name;
  std::optional<OsgtToken> typeToken;
  std::uint32_t elements = 1;
  std::shared_ptr<const std::vector<double>> values;
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    checkNotEnd(context_, token, header.classToken);
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
    } else if (token.isWord("Name")) {
      name = context_.readString("Name");
    } else if (token.isWord("Type")) {
      typeToken = context_.expectWord("Type");
    } else if (token.isWord("NumElements")) {
      elements = context_.readUInt32("NumElements");
    } else if (token.isWord("Elements")) {
      values = readUniformElements();
    } else if (token.kind == OsgtToken::Kind::Word) {
      context_.skipFieldValue();
    }
  }
  const auto skip = [&](std::string why) {
    context_.warn(header.classToken, "uniform '" + name + "' skipped: " + why);
    context_.define(header, std::shared_ptr<const sg::Uniform>());
    return nullptr;
  };
  const std::optional<UniformKind> kind = typeToken ? uniformKindOf(typeToken->word) : std::nullopt;
  if (!kind)
    return skip("type " + (typeToken ? typeToken->describe() : std::string("(none)")) +
                " is not supported");
  if (elements != 1) return skip("uniform arrays are not supported");
  const std::size_t n = std::size_t(uniformComponents(*kind));
  if (!values || values->size() < n) return skip("it holds fewer values than its type needs");
  // A float uniform holds floats: a value past their range (or nan) would read as inf here and
  // could not be written back, since the writer refuses what is not finite.
  if (*kind != UniformKind::Bool && *kind != UniformKind::Int)
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(float((*values)[i]))) return skip("a value is not a finite float");
  const std::vector<double>& v = *values;
  auto uniform = std::make_shared<sg::Uniform>();
  uniform->name = name;
  switch (*kind) {
    case UniformKind::Bool:
      uniform->value = v[0] != 0.0;
      break;
    case UniformKind::Int:
      if (v[0] < -2147483648.0 || v[0] > 2147483647.0) return skip("its value is out of range");
      uniform->value = int(v[0]);
      break;
    case UniformKind::Float:
      uniform->value = float(v[0]);
      break;
    case UniformKind::Vec2:
      uniform->value = glm::vec2(float(v[0]), float(v[1]));
      break;
    case UniformKind::Vec3:
      uniform->value = glm::vec3(float(v[0]), float(v[1]), float(v[2]));
      break;
    case UniformKind::Vec4:
      uniform->value = glm::vec4(float(v[0]), float(v[1]), float(v[2]), float(v[3]));
      break;
    case UniformKind::Mat3: {
      // OpenSceneGraph's element order is OpenGL's: column after column, as GLM stores it.
      glm::mat3 m(1.0f);
      float* p = glm::value_ptr(m);
      for (std::size_t i = 0; i < 9; ++i)
        p[i] = float(v[i]);
      uniform->value = m;
      break;
    }
    case UniformKind::Mat4: {
      glm::mat4 m(1.0f);
      float* p = glm::value_ptr(m);
      for (std::size_t i = 0; i < 16; ++i)
        p[i] = float(v[i]);
      uniform->value = m;
      break;
    }
  }
  context_.define(header, std::shared_ptr<const sg::Uniform>(uniform));
  return uniform;
}

std::shared_ptr<const glm::ivec4> OsgtStateSetReader::readViewportObject(
    const OsgtObjectHeader& header) {
  std::shared_ptr<const glm::ivec4> reused;
  if (context_.reuse(header, reused)) return reused;
  auto area = std::make_shared<glm::ivec4>(0);
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    checkNotEnd(context_, token, header.classToken);
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
    } else if (token.isWord("Area")) {
      for (int i = 0; i < 4; ++i) {
        OsgtToken at = context_.tokens.peek();
        const double value = context_.readDouble("Area");
        if (value < -2147483648.0 || value > 2147483647.0)
          context_.fail(at, "viewport area " + at.describe() + " is out of range");
        (*area)[i] = int(value);
      }
    } else if (token.kind == OsgtToken::Kind::Word) {
      context_.skipFieldValue();
    }
  }
  context_.define(header, std::shared_ptr<const glm::ivec4>(area));
  return area;
}

}  // namespace hes::osgt
