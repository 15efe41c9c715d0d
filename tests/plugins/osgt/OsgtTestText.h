#pragma once

#include <string>

#include "sg/io/ReadResult.h"
#include "sg/nodes/Node.h"

namespace hes_test {

// `body` after the header OpenSceneGraph 3.6.5 writes.
std::string osgtText(const std::string& body);

// A triangle as osg::Geometry with a vertex array of three vertices and `primitives` (the
// inside of a PrimitiveSetList), as OpenSceneGraph lays it out.
std::string triangleGeometry(const std::string& primitives,
                             const std::string& vertices = "0 0 0\n1 0 0\n0 1 0");

// readOsgt with images not loaded, under the name "test.osgt".
sg::NodeResult readOsgtText(const std::string& text);

}  // namespace hes_test
