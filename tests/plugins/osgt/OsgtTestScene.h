#pragma once

#include "sg/core/ref_ptr.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/Node.h"

namespace hes_test {

// A scene with every node type, state and value the .osgt subset carries: a haptic node, a
// transform, a switch, a camera, geometry with every attribute array and several primitive
// modes, a program with awkward shader sources, textures on two units, every uniform type, and
// a geometry and a state set used in several places (shared through UniqueID).
sg::ref_ptr<sg::Group> makeOsgtTestScene();

// Adds a failure for every difference between two scenes: structure, types, names, masks,
// values, and which objects are shared.
void expectSameScene(const sg::Node& expected, const sg::Node& actual);

}  // namespace hes_test
