#include "OsgtGeometryReader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace hes::osgt {

namespace {

// Integer arrays of normals and colours are normalised the way OpenGL does it.
float normalised(float value, ElementType type) {
  switch (type) {
    case ElementType::UInt8:
      return value / 255.0f;
    case ElementType::Int8:
      return std::max(value / 127.0f, -1.0f);
    case ElementType::UInt16:
      return value / 65535.0f;
    case ElementType::Int16:
      return std::max(value / 32767.0f, -1.0f);
    default:
      return value;
  }
}

std::pair<double, double> rangeOf(ElementType type) {
  switch (type) {
    case ElementType::Int8:
      return {-128.0, 127.0};
    case ElementType::UInt8:
      return {0.0, 255.0};
    case ElementType::Int16:
      return {-32768.0, 32767.0};
    case ElementType::UInt16:
      return {0.0, 65535.0};
    case ElementType::Int32:
      return {-2147483648.0, 2147483647.0};
    case ElementType::UInt32:
      return {0.0, 4294967295.0};
    default:
      return {-std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  }
}

bool isInteger(ElementType type) {
  return type != ElementType::Float && type != ElementType::Double;
}

// The binding an array declares, or the one its length implies when it declares none.
sg::Binding bindingFor(const OsgtArray& array, std::size_t vertexCount) {
  if (array.binding) return *array.binding;
  return array.size() == 1 && vertexCount != 1 ? sg::Binding::Overall : sg::Binding::PerVertex;
}

}  // namespace

bool OsgtGeometryReader::readField(const OsgtToken& name) {
  const std::string_view field = name.word;
  if (field == "PrimitiveSetList") {
    const std::uint32_t count = context_.readCount("PrimitiveSetList");
    if (!context_.openListAfterCount(count, "for PrimitiveSetList")) return true;
    while (context_.tokens.peek().kind != OsgtToken::Kind::Close) {
      if (context_.tokens.peek().isWord("NULL")) {
        context_.tokens.next();
        continue;
      }
      if (auto sets = readPrimitiveSet()) primitives_.push_back(std::move(sets));
    }
    context_.tokens.next();
    return true;
  }
  if (field == "VertexArray") {
    vertices_ = readOptionalArray("VertexArray");
  } else if (field == "NormalArray") {
    normals_ = readOptionalArray("NormalArray");
  } else if (field == "ColorArray") {
    colors_ = readOptionalArray("ColorArray");
  } else if (field == "SecondaryColorArray" || field == "FogCoordArray") {
    readOptionalArray(field);  // read for its UniqueID; nothing in sg::Geometry holds it
  } else if (field == "TexCoordArrayList") {
    texCoords_ = readArrayList("TexCoordArrayList");
  } else if (field == "VertexAttribArrayList") {
    attributes_ = readArrayList("VertexAttribArrayList");
  } else {
    return false;
  }
  return true;
}

std::shared_ptr<const OsgtArray> OsgtGeometryReader::readOptionalArray(std::string_view what) {
  if (!context_.openOptionalObject(what)) return nullptr;
  auto array = readArrayObject(what);
  OsgtToken close = context_.tokens.next();
  if (close.kind != OsgtToken::Kind::Close)
    context_.fail(close, "expected '}' after the array of " + std::string(what) + ", found " +
                             close.describe());
  return array;
}

std::vector<std::shared_ptr<const OsgtArray>> OsgtGeometryReader::readArrayList(
    std::string_view what) {
  std::vector<std::shared_ptr<const OsgtArray>> list;
  const std::uint32_t count = context_.readCount(what);
  if (!context_.openListAfterCount(count, "for " + std::string(what))) return list;
  while (context_.tokens.peek().kind != OsgtToken::Kind::Close) {
    if (context_.tokens.peek().isWord("NULL")) {
      context_.tokens.next();
      list.push_back(nullptr);
    } else {
      list.push_back(readArrayObject(what));
    }
  }
  context_.tokens.next();
  return list;
}

std::shared_ptr<const OsgtArray> OsgtGeometryReader::readArrayObject(std::string_view what) {
  OsgtObjectHeader header = context_.beginObject(what);
  std::shared_ptr<const OsgtArray> reused;
  if (context_.reuse(header, reused)) return reused;
  const std::optional<ArrayType> type = arrayTypeOf(header.className());
  if (!type) {
    context_.skipUnknownObject(header, what);
    return nullptr;
  }
  auto array = std::make_shared<OsgtArray>();
  array->type = *type;
  array->line = header.classToken.line;
  array->column = header.classToken.column;
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    if (token.kind == OsgtToken::Kind::End)
      context_.fail(token, "unbalanced braces: the file ends inside " +
                               header.classToken.describe() + " begun at line " +
                               std::to_string(header.classToken.line));
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
    } else if (token.isWord("Binding")) {
      OsgtToken value = context_.expectWord("Binding");
      bool known = false;
      array->binding = bindingOf(value.word, known);
      if (!known) context_.warn(value, "unknown binding " + value.describe() + " ignored");
    } else if (token.isWord("vector")) {
      const std::uint32_t elements =
          context_.readCount(header.className(), 2 * std::size_t(type->components));
      context_.expectOpen("for the elements of " + std::string(header.className()));
      readArrayValues(*array, elements);
    } else if (token.kind == OsgtToken::Kind::Word) {
      context_.skipFieldValue();
    }
  }
  context_.define(header, std::shared_ptr<const OsgtArray>(array));
  return array;
}

void OsgtGeometryReader::readArrayValues(OsgtArray& array, std::uint32_t elements) {
  const std::size_t count = std::size_t(elements) * std::size_t(array.type.components);
  array.values.reserve(count);
  const auto [low, high] = rangeOf(array.type.element);
  const std::string what(array.type.name);
  for (std::size_t i = 0; i < count; ++i) {
    const OsgtToken& next = context_.tokens.peek();
    if (next.kind == OsgtToken::Kind::Close)
      context_.fail(next, what + " declares " + std::to_string(elements) + " elements but has " +
                              std::to_string(i / std::size_t(array.type.components)));
    if (!isInteger(array.type.element)) {
      // Doubles too end up in sg::Geometry's float arrays.
      array.values.push_back(context_.readFloat(what));
      continue;
    }
    OsgtToken at = next;
    const double value = context_.readDouble(what);
    if (value < low || value > high || value != std::floor(value))
      context_.fail(at, "value " + at.describe() + " does not fit the elements of " + what);
    array.values.push_back(float(value));
  }
  OsgtToken close = context_.tokens.next();
  if (close.kind != OsgtToken::Kind::Close)
    context_.fail(
        close, what + " has more than the " + std::to_string(elements) + " elements it declares");
}

std::shared_ptr<const OsgtPrimitiveSets> OsgtGeometryReader::readPrimitiveSet() {
  OsgtObjectHeader header = context_.beginObject("a primitive set");
  std::shared_ptr<const OsgtPrimitiveSets> reused;
  if (context_.reuse(header, reused)) return reused;
  const OsgtClass cls = classOf(header.className());
  std::uint64_t maxIndex = 0;
  switch (cls) {
    case OsgtClass::DrawElementsUByte:
      maxIndex = 0xff;
      break;
    case OsgtClass::DrawElementsUShort:
      maxIndex = 0xffff;
      break;
    case OsgtClass::DrawElementsUInt:
      maxIndex = 0xffffffff;
      break;
    case OsgtClass::DrawArrays:
    case OsgtClass::DrawArrayLengths:
      break;
    default:
      context_.skipUnknownObject(header, "PrimitiveSetList");
      return nullptr;
  }
  const std::string what(header.className());
  // OpenSceneGraph leaves out fields at their defaults: Mode POINTS, First 0, Count 0.
  std::optional<sg::PrimitiveMode> mode = sg::PrimitiveMode::Points;
  std::int64_t first = 0;
  std::int64_t count = 0;
  std::vector<std::uint32_t> values;
  OsgtToken modeToken = header.classToken;
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    if (token.kind == OsgtToken::Kind::End)
      context_.fail(token, "unbalanced braces: the file ends inside " +
                               header.classToken.describe() + " begun at line " +
                               std::to_string(header.classToken.line));
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
    } else if (token.isWord("Mode")) {
      modeToken = context_.expectWord("Mode");
      mode = primitiveModeOf(modeToken.word);
    } else if (token.isWord("First") || token.isWord("Count")) {
      OsgtToken at = context_.tokens.peek();
      const std::int64_t v = context_.readInteger(token.word);
      if (v < 0 || v > std::int64_t(std::numeric_limits<std::uint32_t>::max()))
        context_.fail(
            at, std::string(token.word) + " " + at.describe() + " of " + what + " is out of range");
      (token.isWord("First") ? first : count) = v;
    } else if (token.isWord("vector")) {
      const std::uint32_t n = context_.readCount(what);
      context_.expectOpen("for the elements of " + what);
      values.reserve(n);
      for (std::uint32_t i = 0; i < n; ++i) {
        OsgtToken at = context_.tokens.peek();
        if (at.kind == OsgtToken::Kind::Close)
          context_.fail(at, what + " declares " + std::to_string(n) + " elements but has " +
                                std::to_string(i));
        const std::int64_t v = context_.readInteger(what);
        if (v < 0 ||
            std::uint64_t(v) > (cls == OsgtClass::DrawArrayLengths ? 0xffffffffu : maxIndex))
          context_.fail(at, "value " + at.describe() + " does not fit " + what);
        values.push_back(std::uint32_t(v));
      }
      OsgtToken close = context_.tokens.next();
      if (close.kind != OsgtToken::Kind::Close)
        context_.fail(close,
                      what + " has more than the " + std::to_string(n) + " elements it declares");
    } else if (token.kind == OsgtToken::Kind::Word) {
      context_.skipFieldValue();
    }
  }
  auto sets = std::make_shared<OsgtPrimitiveSets>();
  sets->line = header.classToken.line;
  sets->column = header.classToken.column;
  if (!mode) {
    context_.warn(modeToken, "primitive mode " + modeToken.describe() +
                                 " is not supported; the primitive set is skipped");
  } else if (cls == OsgtClass::DrawArrays) {
    sets->sets.push_back(
        sg::PrimitiveSet::arrays(*mode, std::uint32_t(first), std::uint32_t(count)));
  } else if (cls == OsgtClass::DrawArrayLengths) {
    std::uint64_t start = std::uint64_t(first);
    for (std::uint32_t length : values) {
      if (start > std::numeric_limits<std::uint32_t>::max())
        context_.fail(header.classToken, what + " draws past 2^32 vertices");
      sets->sets.push_back(sg::PrimitiveSet::arrays(*mode, std::uint32_t(start), length));
      start += length;
    }
  } else {
    sets->sets.push_back(sg::PrimitiveSet::elements(*mode, std::move(values)));
  }
  context_.define(header, std::shared_ptr<const OsgtPrimitiveSets>(sets));
  return sets;
}

void OsgtGeometryReader::finish(const OsgtToken& classToken, sg::Geometry& geometry,
                                const OsgtUserValues* user) {
  const auto warnAt = [&](const OsgtArray& array, std::string message) {
    OsgtToken at;
    at.line = array.line;
    at.column = array.column;
    context_.warn(at, std::move(message));
  };

  if (vertices_) {
    const OsgtArray& a = *vertices_;
    const int c = a.type.components;
    if (c < 2) {
      warnAt(a, std::string(a.type.name) + " cannot hold vertices; ignored");
    } else {
      geometry.vertices.resize(a.size());
      for (std::size_t i = 0; i < a.size(); ++i)
        geometry.vertices[i] =
            glm::vec3(a.values[i * c], a.values[i * c + 1], c > 2 ? a.values[i * c + 2] : 0.0f);
    }
  }
  const std::size_t n = geometry.vertices.size();

  for (const auto& sets : primitives_) {
    for (const auto& set : sets->sets) {
      OsgtToken at;
      at.line = sets->line;
      at.column = sets->column;
      if (set.indexed()) {
        for (std::uint32_t index : set.indices)
          if (index >= n)
            context_.fail(at, "index " + std::to_string(index) +
                                  " is out of range: the vertex array has " + std::to_string(n) +
                                  " vertices");
      } else if (std::uint64_t(set.first) + set.count > n) {
        context_.fail(at, "vertices " + std::to_string(set.first) + " to " +
                              std::to_string(std::uint64_t(set.first) + set.count - 1) +
                              " are out of range: the vertex array has " + std::to_string(n) +
                              " vertices");
      }
      geometry.primitives.push_back(set);
    }
  }
  const std::size_t setCount = geometry.primitives.size();

  // Whether an attribute array's length fits its binding; warns and says no when it does not.
  const auto fits = [&](const OsgtArray& a, sg::Binding binding, const char* what) {
    std::size_t expected = 0;
    switch (binding) {
      case sg::Binding::Off:
        return false;
      case sg::Binding::Overall:
        expected = 1;
        break;
      case sg::Binding::PerPrimitiveSet:
        expected = setCount;
        break;
      case sg::Binding::PerVertex:
        expected = n;
        break;
    }
    if (binding == sg::Binding::Overall ? a.size() >= 1 : a.size() == expected) return true;
    warnAt(a, std::string(what) + " has " + std::to_string(a.size()) + " entries where " +
                  std::to_string(expected) + " were expected; ignored");
    return false;
  };

  if (normals_) {
    const OsgtArray& a = *normals_;
    const sg::Binding binding = bindingFor(a, n);
    const int c = a.type.components;
    if (c != 3) {
      warnAt(a, std::string(a.type.name) + " cannot hold normals; ignored");
    } else if (fits(a, binding, "NormalArray")) {
      const std::size_t count = binding == sg::Binding::Overall ? 1 : a.size();
      geometry.normals.resize(count);
      for (std::size_t i = 0; i < count; ++i)
        geometry.normals[i] = glm::vec3(normalised(a.values[i * 3], a.type.element),
                                        normalised(a.values[i * 3 + 1], a.type.element),
                                        normalised(a.values[i * 3 + 2], a.type.element));
      geometry.normalBinding = binding;
    }
  }

  if (colors_) {
    const OsgtArray& a = *colors_;
    const sg::Binding binding = bindingFor(a, n);
    const int c = a.type.components;
    if (c != 3 && c != 4) {
      warnAt(a, std::string(a.type.name) + " cannot hold colours; ignored");
    } else if (fits(a, binding, "ColorArray")) {
      const std::size_t count = binding == sg::Binding::Overall ? 1 : a.size();
      geometry.colors.resize(count);
      for (std::size_t i = 0; i < count; ++i) {
        glm::vec4 color(1.0f);
        for (int k = 0; k < c; ++k)
          color[k] = normalised(a.values[i * c + k], a.type.element);
        geometry.colors[i] = color;
      }
      geometry.colorBinding = binding;
    }
  }

  geometry.texCoords.assign(texCoords_.size(), {});
  for (std::size_t unit = 0; unit < texCoords_.size(); ++unit) {
    if (!texCoords_[unit]) continue;
    const OsgtArray& a = *texCoords_[unit];
    const int c = a.type.components;
    if (a.size() != n) {
      warnAt(a, "texture coordinates of unit " + std::to_string(unit) + " have " +
                    std::to_string(a.size()) + " entries for " + std::to_string(n) +
                    " vertices; ignored");
      continue;
    }
    auto& coords = geometry.texCoords[unit];
    coords.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      coords[i] = glm::vec2(a.values[i * c], c > 1 ? a.values[i * c + 1] : 0.0f);
  }
  while (!geometry.texCoords.empty() && geometry.texCoords.back().empty())
    geometry.texCoords.pop_back();

  // Tangents travel as a vertex attribute whose index HES names in the user data.
  if (const double* index = user ? user->number("hes.tangentAttribute") : nullptr) {
    if (*index >= 0 && *index < double(attributes_.size()) && attributes_[std::size_t(*index)]) {
      const OsgtArray& a = *attributes_[std::size_t(*index)];
      const int c = a.type.components;
      if ((c == 3 || c == 4) && a.size() == n) {
        geometry.tangents.resize(n);
        for (std::size_t i = 0; i < n; ++i)
          geometry.tangents[i] =
              glm::vec4(a.values[i * c], a.values[i * c + 1], a.values[i * c + 2],
                        c == 4 ? a.values[i * c + 3] : 1.0f);
      } else {
        warnAt(a, "tangent array does not match the vertices; ignored");
      }
    } else {
      context_.warn(classToken, "the tangent attribute named in the user data is missing");
    }
  }
  geometry.dirty();
}

}  // namespace hes::osgt
