#include "render/DrawList.h"

#include <algorithm>

namespace hes::render {

ResolvedState ResolvedState::overriddenBy(const sg::StateSet& stateSet) const {
  ResolvedState out = *this;
  if (!stateSet.program.empty()) out.program = &stateSet.program;
  if (stateSet.faceCulling) out.faceCulling = *stateSet.faceCulling;
  for (const auto& [unit, texture] : stateSet.textures)
    out.textures[unit] = &texture;
  for (const sg::Uniform& uniform : stateSet.uniforms) {
    auto same = std::find_if(out.uniforms.begin(), out.uniforms.end(),
                             [&](const sg::Uniform* u) { return u->name == uniform.name; });
    if (same != out.uniforms.end())
      *same = &uniform;
    else
      out.uniforms.push_back(&uniform);
  }
  return out;
}

void DrawList::clear() {
  states.clear();
  states.emplace_back();
  items.clear();
  bound = sg::BoundingBox{};
}

}  // namespace hes::render
