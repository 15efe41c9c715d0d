#pragma once

#include "OsgtWriteState.h"
#include "sg/nodes/Geometry.h"

namespace hes::osgt {

// Writes the fields osg::Geometry adds to a node, in the order OpenSceneGraph's serializer reads
// them: primitive sets first (a PrimitiveSetList after VertexArray is silently dropped by it),
// then the vertex, normal, colour, texture-coordinate and vertex-attribute arrays.
void writeGeometryFields(OsgtWriteState& state, const sg::Geometry& geometry);

}  // namespace hes::osgt
