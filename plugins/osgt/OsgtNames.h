#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "sg/nodes/Geometry.h"
#include "sg/nodes/PrimitiveSet.h"
#include "sg/state/Program.h"
#include "sg/state/StateSet.h"
#include "sg/state/Texture.h"

// The OpenSceneGraph class names and enum spellings this subset understands, in one place, as
// OpenSceneGraph 3.6's serializers write them (src/osgWrappers/serializers/osg).
namespace hes::osgt {

enum class OsgtClass {
  Unknown,
  Node,
  Group,
  Geode,
  MatrixTransform,
  Switch,
  Camera,
  Geometry,
  DrawArrays,
  DrawArrayLengths,
  DrawElementsUByte,
  DrawElementsUShort,
  DrawElementsUInt,
  StateSet,
  Program,
  Shader,
  Texture2D,
  Uniform,
  Viewport,
  CullFace,
  UserDataContainer,
  ValueObject,
  Array,
};

OsgtClass classOf(std::string_view className);

// How an osg::*Array class stores its elements.
enum class ElementType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float, Double };

struct ArrayType {
  std::string_view name;  // "osg::Vec3Array"
  int components = 0;
  ElementType element = ElementType::Float;
};

std::optional<ArrayType> arrayTypeOf(std::string_view className);
// Uniform element arrays are named without the namespace ("FloatArray").
std::optional<ArrayType> uniformArrayTypeOf(std::string_view name);

// Primitive modes as OpenSceneGraph writes them ("TRIANGLES"); reading also takes "GL_TRIANGLES".
std::optional<sg::PrimitiveMode> primitiveModeOf(std::string_view name);
const char* primitiveModeName(sg::PrimitiveMode mode);

// BIND_UNDEFINED reads as nullopt: the caller decides from the array's length.
std::optional<sg::Binding> bindingOf(std::string_view name, bool& known);
const char* bindingName(sg::Binding binding);

std::optional<sg::Wrap> wrapOf(std::string_view name);
const char* wrapName(sg::Wrap wrap);
std::optional<sg::Filter> filterOf(std::string_view name);
const char* filterName(sg::Filter filter);

// osg::CullFace's Mode: FRONT, BACK (its default, which OpenSceneGraph leaves unwritten) and
// FRONT_AND_BACK; never Off, which is the GL_CULL_FACE mode's business.
std::optional<sg::FaceCulling> cullFaceModeOf(std::string_view name);
const char* cullFaceModeName(sg::FaceCulling culling);

std::optional<sg::ShaderStage> shaderStageOf(std::string_view name);
const char* shaderStageName(sg::ShaderStage stage);

// The uniform types sg::UniformValue can hold.
enum class UniformKind { Bool, Int, Float, Vec2, Vec3, Vec4, Mat3, Mat4 };
std::optional<UniformKind> uniformKindOf(std::string_view typeName);
const char* uniformTypeName(UniformKind kind);
int uniformComponents(UniformKind kind);

}  // namespace hes::osgt
