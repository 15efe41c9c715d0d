#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <map>
#include <vector>

#include "sg/math/BoundingBox.h"
#include "sg/nodes/Geometry.h"
#include "sg/state/StateSet.h"

namespace hes::render {

// The state a geometry is drawn with once the state sets on its path are merged: the nearest
// program, textures per unit and uniforms by name, each from the deepest state set that names it.
// Pointers refer into the scene's state sets and are valid while the scene is unchanged.
struct ResolvedState {
  const sg::Program* program = nullptr;  // null: the default program
  std::map<unsigned, const sg::Texture*> textures;
  std::vector<const sg::Uniform*> uniforms;
  sg::FaceCulling faceCulling = sg::FaceCulling::Off;

  // This state with `stateSet` on top of it.
  ResolvedState overriddenBy(const sg::StateSet& stateSet) const;
};

struct DrawItem {
  const sg::Geometry* geometry = nullptr;
  glm::dmat4 matrix{1.0};  // local -> world
  std::size_t state = 0;   // index into DrawList::states
};

// One frame's worth of work: what to draw, with which state, and the bound of it all in world
// coordinates. states[0] is the empty state (default program, nothing bound).
struct DrawList {
  std::vector<ResolvedState> states;
  std::vector<DrawItem> items;
  sg::BoundingBox bound;

  void clear();
};

}  // namespace hes::render
