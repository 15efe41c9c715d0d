#include "OsgtNames.h"

#include <array>
#include <utility>

namespace hes::osgt {

namespace {

template <class T, std::size_t N>
std::optional<T> lookup(const std::array<std::pair<std::string_view, T>, N>& table,
                        std::string_view name) {
  for (const auto& [key, value] : table)
    if (key == name) return value;
  return std::nullopt;
}

template <class T, std::size_t N>
const char* reverseLookup(const std::array<std::pair<std::string_view, T>, N>& table, T value) {
  for (const auto& [key, v] : table)
    if (v == value) return key.data();
  return "";
}

// OpenSceneGraph's GL enum names drop the GL_ prefix; files written by hand often keep it.
std::string_view withoutGlPrefix(std::string_view name) {
  return name.substr(0, 3) == "GL_" ? name.substr(3) : name;
}

constexpr std::array<std::pair<std::string_view, OsgtClass>, 28> kClasses{{
    {"osg::Node", OsgtClass::Node},
    {"osg::Group", OsgtClass::Group},
    {"osg::Geode", OsgtClass::Geode},
    {"osg::MatrixTransform", OsgtClass::MatrixTransform},
    {"osg::Switch", OsgtClass::Switch},
    {"osg::Camera", OsgtClass::Camera},
    {"osg::Geometry", OsgtClass::Geometry},
    {"osg::DrawArrays", OsgtClass::DrawArrays},
    {"osg::DrawArrayLengths", OsgtClass::DrawArrayLengths},
    {"osg::DrawElementsUByte", OsgtClass::DrawElementsUByte},
    {"osg::DrawElementsUShort", OsgtClass::DrawElementsUShort},
    {"osg::DrawElementsUInt", OsgtClass::DrawElementsUInt},
    {"osg::StateSet", OsgtClass::StateSet},
    {"osg::Program", OsgtClass::Program},
    {"osg::Shader", OsgtClass::Shader},
    {"osg::Texture2D", OsgtClass::Texture2D},
    {"osg::Uniform", OsgtClass::Uniform},
    {"osg::Viewport", OsgtClass::Viewport},
    {"osg::CullFace", OsgtClass::CullFace},
    {"osg::DefaultUserDataContainer", OsgtClass::UserDataContainer},
    {"osg::StringValueObject", OsgtClass::ValueObject},
    {"osg::DoubleValueObject", OsgtClass::ValueObject},
    {"osg::FloatValueObject", OsgtClass::ValueObject},
    {"osg::IntValueObject", OsgtClass::ValueObject},
    {"osg::UIntValueObject", OsgtClass::ValueObject},
    {"osg::BoolValueObject", OsgtClass::ValueObject},
    {"osg::ShortValueObject", OsgtClass::ValueObject},
    {"osg::UShortValueObject", OsgtClass::ValueObject},
}};

constexpr std::array<ArrayType, 25> kArrays{{
    {"osg::FloatArray", 1, ElementType::Float},   {"osg::Vec2Array", 2, ElementType::Float},
    {"osg::Vec3Array", 3, ElementType::Float},    {"osg::Vec4Array", 4, ElementType::Float},
    {"osg::DoubleArray", 1, ElementType::Double}, {"osg::Vec2dArray", 2, ElementType::Double},
    {"osg::Vec3dArray", 3, ElementType::Double},  {"osg::Vec4dArray", 4, ElementType::Double},
    {"osg::ByteArray", 1, ElementType::Int8},     {"osg::Vec2bArray", 2, ElementType::Int8},
    {"osg::Vec3bArray", 3, ElementType::Int8},    {"osg::Vec4bArray", 4, ElementType::Int8},
    {"osg::UByteArray", 1, ElementType::UInt8},   {"osg::Vec2ubArray", 2, ElementType::UInt8},
    {"osg::Vec3ubArray", 3, ElementType::UInt8},  {"osg::Vec4ubArray", 4, ElementType::UInt8},
    {"osg::ShortArray", 1, ElementType::Int16},   {"osg::Vec2sArray", 2, ElementType::Int16},
    {"osg::Vec3sArray", 3, ElementType::Int16},   {"osg::Vec4sArray", 4, ElementType::Int16},
    {"osg::UShortArray", 1, ElementType::UInt16}, {"osg::IntArray", 1, ElementType::Int32},
    {"osg::UIntArray", 1, ElementType::UInt32},   {"osg::Vec2iArray", 2, ElementType::Int32},
    {"osg::Vec3iArray", 3, ElementType::Int32},
}};

constexpr std::array<std::pair<std::string_view, sg::PrimitiveMode>, 10> kModes{{
    {"POINTS", sg::PrimitiveMode::Points},
    {"LINES", sg::PrimitiveMode::Lines},
    {"LINE_LOOP", sg::PrimitiveMode::LineLoop},
    {"LINE_STRIP", sg::PrimitiveMode::LineStrip},
    {"TRIANGLES", sg::PrimitiveMode::Triangles},
    {"TRIANGLE_STRIP", sg::PrimitiveMode::TriangleStrip},
    {"TRIANGLE_FAN", sg::PrimitiveMode::TriangleFan},
    {"QUADS", sg::PrimitiveMode::Quads},
    {"QUAD_STRIP", sg::PrimitiveMode::QuadStrip},
    {"POLYGON", sg::PrimitiveMode::Polygon},
}};

constexpr std::array<std::pair<std::string_view, sg::Binding>, 4> kBindings{{
    {"BIND_OFF", sg::Binding::Off},
    {"BIND_OVERALL", sg::Binding::Overall},
    {"BIND_PER_PRIMITIVE_SET", sg::Binding::PerPrimitiveSet},
    {"BIND_PER_VERTEX", sg::Binding::PerVertex},
}};

constexpr std::array<std::pair<std::string_view, sg::FaceCulling>, 3> kCullFaceModes{{
    {"FRONT", sg::FaceCulling::Front},
    {"BACK", sg::FaceCulling::Back},
    {"FRONT_AND_BACK", sg::FaceCulling::FrontAndBack},
}};

constexpr std::array<std::pair<std::string_view, sg::Wrap>, 6> kWraps{{
    {"REPEAT", sg::Wrap::Repeat},
    {"CLAMP_TO_EDGE", sg::Wrap::ClampToEdge},
    {"CLAMP_TO_BORDER", sg::Wrap::ClampToBorder},
    {"MIRROR", sg::Wrap::MirroredRepeat},
    {"MIRRORED_REPEAT", sg::Wrap::MirroredRepeat},
    // GL_CLAMP is gone from core profiles; its nearest modern meaning.
    {"CLAMP", sg::Wrap::ClampToEdge},
}};

constexpr std::array<std::pair<std::string_view, sg::Filter>, 6> kFilters{{
    {"NEAREST", sg::Filter::Nearest},
    {"LINEAR", sg::Filter::Linear},
    {"NEAREST_MIPMAP_NEAREST", sg::Filter::NearestMipmapNearest},
    {"LINEAR_MIPMAP_NEAREST", sg::Filter::LinearMipmapNearest},
    {"NEAREST_MIPMAP_LINEAR", sg::Filter::NearestMipmapLinear},
    {"LINEAR_MIPMAP_LINEAR", sg::Filter::LinearMipmapLinear},
}};

constexpr std::array<std::pair<std::string_view, sg::ShaderStage>, 6> kStages{{
    {"VERTEX", sg::ShaderStage::Vertex},
    {"FRAGMENT", sg::ShaderStage::Fragment},
    {"GEOMETRY", sg::ShaderStage::Geometry},
    {"TESSCONTROL", sg::ShaderStage::TessControl},
    {"TESSEVALUATION", sg::ShaderStage::TessEvaluation},
    {"COMPUTE", sg::ShaderStage::Compute},
}};

constexpr std::array<std::pair<std::string_view, UniformKind>, 8> kUniformKinds{{
    {"BOOL", UniformKind::Bool},
    {"INT", UniformKind::Int},
    {"FLOAT", UniformKind::Float},
    {"FLOAT_VEC2", UniformKind::Vec2},
    {"FLOAT_VEC3", UniformKind::Vec3},
    {"FLOAT_VEC4", UniformKind::Vec4},
    {"FLOAT_MAT3", UniformKind::Mat3},
    {"FLOAT_MAT4", UniformKind::Mat4},
}};

}  // namespace

OsgtClass classOf(std::string_view className) {
  if (auto c = lookup(kClasses, className)) return *c;
  if (arrayTypeOf(className)) return OsgtClass::Array;
  return OsgtClass::Unknown;
}

std::optional<ArrayType> arrayTypeOf(std::string_view className) {
  for (const auto& type : kArrays)
    if (type.name == className) return type;
  return std::nullopt;
}

std::optional<ArrayType> uniformArrayTypeOf(std::string_view name) {
  for (const auto& type : kArrays)
    if (type.components == 1 && type.name.substr(5) == name) return type;
  return std::nullopt;
}

std::optional<sg::PrimitiveMode> primitiveModeOf(std::string_view name) {
  return lookup(kModes, withoutGlPrefix(name));
}
const char* primitiveModeName(sg::PrimitiveMode mode) {
  return reverseLookup(kModes, mode);
}

std::optional<sg::Binding> bindingOf(std::string_view name, bool& known) {
  known = true;
  if (auto b = lookup(kBindings, name)) return b;
  known = name == "BIND_UNDEFINED";
  return std::nullopt;
}
const char* bindingName(sg::Binding binding) {
  return reverseLookup(kBindings, binding);
}

std::optional<sg::Wrap> wrapOf(std::string_view name) {
  return lookup(kWraps, withoutGlPrefix(name));
}
const char* wrapName(sg::Wrap wrap) {
  return reverseLookup(kWraps, wrap);
}

std::optional<sg::FaceCulling> cullFaceModeOf(std::string_view name) {
  return lookup(kCullFaceModes, withoutGlPrefix(name));
}
const char* cullFaceModeName(sg::FaceCulling culling) {
  return reverseLookup(kCullFaceModes, culling);
}

std::optional<sg::Filter> filterOf(std::string_view name) {
  return lookup(kFilters, withoutGlPrefix(name));
}
const char* filterName(sg::Filter filter) {
  return reverseLookup(kFilters, filter);
}

std::optional<sg::ShaderStage> shaderStageOf(std::string_view name) {
  return lookup(kStages, name);
}
const char* shaderStageName(sg::ShaderStage stage) {
  return reverseLookup(kStages, stage);
}

std::optional<UniformKind> uniformKindOf(std::string_view typeName) {
  if (auto k = lookup(kUniformKinds, typeName)) return k;
  // Samplers and unsigned scalars are single integers to a shader.
  if (typeName == "UNSIGNED_INT" || typeName.find("SAMPLER_") != std::string_view::npos)
    return UniformKind::Int;
  return std::nullopt;
}
const char* uniformTypeName(UniformKind kind) {
  return reverseLookup(kUniformKinds, kind);
}
int uniformComponents(UniformKind kind) {
  switch (kind) {
    case UniformKind::Bool:
    case UniformKind::Int:
    case UniformKind::Float:
      return 1;
    case UniformKind::Vec2:
      return 2;
    case UniformKind::Vec3:
      return 3;
    case UniformKind::Vec4:
      return 4;
    case UniformKind::Mat3:
      return 9;
    case UniformKind::Mat4:
      return 16;
  }
  return 1;
}

}  // namespace hes::osgt
