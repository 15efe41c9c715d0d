#include "pipeline/stage/Stage.h"

namespace hes::pipeline {

const char* toString(DataType type) {
  switch (type) {
    case DataType::ImageVolume:
      return "ImageVolume";
    case DataType::LabelVolume:
      return "LabelVolume";
    case DataType::SurfaceMesh:
      return "SurfaceMesh";
    case DataType::TextureSet:
      return "TextureSet";
    case DataType::Scene:
      return "Scene";
  }
  return "unknown";
}

const char* toString(ParameterType type) {
  switch (type) {
    case ParameterType::Int:
      return "int";
    case ParameterType::Double:
      return "double";
    case ParameterType::String:
      return "string";
    case ParameterType::Bool:
      return "bool";
    case ParameterType::IVec3List:
      return "ivec3 list";
    case ParameterType::DVec3List:
      return "dvec3 list";
  }
  return "unknown";
}

std::variant<ParameterValues, sg::Diagnostic> Stage::resolve(const ParameterValues& values) const {
  const auto specs = parameters();
  for (const auto& [key, value] : values) {
    bool known = false;
    for (const auto& spec : specs)
      known = known || spec.name == key;
    if (!known) {
      return sg::Diagnostic::inFile(name(), "stage '" + name() + "' has no parameter '" + key +
                                                "' (see 'hes-pipeline stages')");
    }
  }
  ParameterValues resolved;
  for (const auto& spec : specs) {
    auto found = values.find(spec.name);
    if (found != values.end()) {
      resolved[spec.name] = found->second;
    } else if (spec.required) {
      return sg::Diagnostic::inFile(
          name(), "stage '" + name() + "' needs the parameter '" + spec.name + "'");
    } else {
      resolved[spec.name] = spec.defaultText;
    }
  }
  return resolved;
}

}  // namespace hes::pipeline
