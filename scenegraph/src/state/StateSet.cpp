#include "sg/state/StateSet.h"

namespace sg {

void StateSet::setUniform(const std::string& name, UniformValue value) {
  for (auto& u : uniforms)
    if (u.name == name) {
      u.value = std::move(value);
      return;
    }
  uniforms.push_back(Uniform{name, std::move(value)});
}

const Uniform* StateSet::findUniform(const std::string& name) const {
  for (const auto& u : uniforms)
    if (u.name == name) return &u;
  return nullptr;
}

}  // namespace sg
