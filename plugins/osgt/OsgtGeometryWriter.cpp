#include "OsgtGeometryWriter.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "OsgtNames.h"

namespace hes::osgt {

namespace {

template <int N>
void requireFinite(const sg::Geometry& geometry, const std::vector<glm::vec<N, float>>& values,
                   const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i)
    for (int k = 0; k < N; ++k)
      if (!std::isfinite(values[i][k]))
        throw OsgtWriteError("geometry '" + geometry.name + "': " + what + " " + std::to_string(i) +
                             " is not a finite number");
}

template <int N>
void writeArray(OsgtWriteState& state, const char* field, const char* className,
                const std::vector<glm::vec<N, float>>& values, sg::Binding binding) {
  OsgtTextWriter& out = state.out;
  if (field) out.open(std::string(field) + " TRUE");
  out.open(className);
  out.begin().word("UniqueID").number(state.out.nextId()).end();
  out.begin().word("Binding").word(bindingName(binding)).end();
  out.begin().word("vector").number(std::int64_t(values.size())).openHere();
  for (const auto& v : values) {
    out.begin();
    for (int k = 0; k < N; ++k)
      out.number(v[k]);
    out.end();
  }
  out.close();
  out.close();
  if (field) out.close();
}

void writePrimitiveSet(OsgtWriteState& state, const sg::PrimitiveSet& set) {
  OsgtTextWriter& out = state.out;
  if (!set.indexed()) {
    out.open("osg::DrawArrays");
    out.begin().word("UniqueID").number(out.nextId()).end();
    out.begin().word("Mode").word(primitiveModeName(set.mode)).end();
    out.begin().word("First").number(set.first).end();
    out.begin().word("Count").number(set.count).end();
    out.close();
    return;
  }
  const std::uint32_t maxIndex = *std::max_element(set.indices.begin(), set.indices.end());
  out.open(maxIndex <= 0xffff ? "osg::DrawElementsUShort" : "osg::DrawElementsUInt");
  out.begin().word("UniqueID").number(out.nextId()).end();
  out.begin().word("Mode").word(primitiveModeName(set.mode)).end();
  out.begin().word("vector").number(std::int64_t(set.indices.size())).openHere();
  constexpr std::size_t kPerLine = 12;
  for (std::size_t i = 0; i < set.indices.size(); i += kPerLine) {
    out.begin();
    for (std::size_t k = i; k < std::min(i + kPerLine, set.indices.size()); ++k)
      out.number(set.indices[k]);
    out.end();
  }
  out.close();
  out.close();
}

// Writes `NAME N { array | NULL ... }` for arrays indexed by unit or attribute number.
void writeArrayList(OsgtWriteState& state, const char* name,
                    const std::vector<const std::vector<glm::vec2>*>& vec2s) {
  OsgtTextWriter& out = state.out;
  out.begin().word(name).number(std::int64_t(vec2s.size())).openHere();
  for (const auto* values : vec2s) {
    if (values)
      writeArray<2>(state, nullptr, "osg::Vec2Array", *values, sg::Binding::PerVertex);
    else
      out.line("NULL");
  }
  out.close();
}

}  // namespace

void writeGeometryFields(OsgtWriteState& state, const sg::Geometry& geometry) {
  requireFinite<3>(geometry, geometry.vertices, "vertex");
  requireFinite<3>(geometry, geometry.normals, "normal");
  requireFinite<4>(geometry, geometry.colors, "colour");
  requireFinite<4>(geometry, geometry.tangents, "tangent");
  for (const auto& unit : geometry.texCoords)
    requireFinite<2>(geometry, unit, "texture coordinate");
  if (std::string problem = geometry.validate(); !problem.empty())
    throw OsgtWriteError("geometry '" + geometry.name + "': " + problem);

  OsgtTextWriter& out = state.out;
  out.line("UseVertexBufferObjects TRUE");
  if (!geometry.primitives.empty()) {
    out.begin().word("PrimitiveSetList").number(std::int64_t(geometry.primitives.size()));
    out.openHere();
    for (const auto& set : geometry.primitives)
      writePrimitiveSet(state, set);
    out.close();
  }
  if (!geometry.vertices.empty())
    writeArray<3>(state, "VertexArray", "osg::Vec3Array", geometry.vertices,
                  sg::Binding::PerVertex);
  if (!geometry.normals.empty() && geometry.normalBinding != sg::Binding::Off)
    writeArray<3>(state, "NormalArray", "osg::Vec3Array", geometry.normals, geometry.normalBinding);
  if (!geometry.colors.empty() && geometry.colorBinding != sg::Binding::Off)
    writeArray<4>(state, "ColorArray", "osg::Vec4Array", geometry.colors, geometry.colorBinding);

  std::vector<const std::vector<glm::vec2>*> units;
  for (const auto& unit : geometry.texCoords)
    units.push_back(unit.empty() ? nullptr : &unit);
  while (!units.empty() && !units.back())
    units.pop_back();
  if (!units.empty()) writeArrayList(state, "TexCoordArrayList", units);

  if (!geometry.tangents.empty()) {
    out.begin().word("VertexAttribArrayList").number(kTangentAttribute + 1).openHere();
    for (std::uint32_t i = 0; i < kTangentAttribute; ++i)
      out.line("NULL");
    writeArray<4>(state, nullptr, "osg::Vec4Array", geometry.tangents, sg::Binding::PerVertex);
    out.close();
  }
}

}  // namespace hes::osgt
