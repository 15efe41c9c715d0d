#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "OsgtReadContext.h"
#include "sg/nodes/Geometry.h"

namespace hes::osgt {

// Reads the fields osg::Geometry adds to a node: primitive sets and attribute arrays. Arrays are
// collected as read and turned into sg::Geometry members by finish(), because OpenSceneGraph
// writes the primitive sets before the vertices they index.
class OsgtGeometryReader {
 public:
  explicit OsgtGeometryReader(OsgtReadContext& context) : context_(context) {}

  // Reads the value of field `name` if it is one of osg::Geometry's; false if it is not.
  bool readField(const OsgtToken& name);
  // Fills `geometry`; fails on an index past the vertex array, drops (with a warning) attribute
  // arrays whose length does not fit their binding.
  void finish(const OsgtToken& classToken, sg::Geometry& geometry, const OsgtUserValues* user);

  // An osg::*Array object (`osg::Vec3Array { ... }`); null if it was skipped.
  std::shared_ptr<const OsgtArray> readArrayObject(std::string_view what);

 private:
  std::shared_ptr<const OsgtArray> readOptionalArray(std::string_view what);
  std::vector<std::shared_ptr<const OsgtArray>> readArrayList(std::string_view what);
  std::shared_ptr<const OsgtPrimitiveSets> readPrimitiveSet();
  void readArrayValues(OsgtArray& array, std::uint32_t elements);

  OsgtReadContext& context_;
  std::vector<std::shared_ptr<const OsgtPrimitiveSets>> primitives_;
  std::shared_ptr<const OsgtArray> vertices_;
  std::shared_ptr<const OsgtArray> normals_;
  std::shared_ptr<const OsgtArray> colors_;
  std::vector<std::shared_ptr<const OsgtArray>> texCoords_;
  std::vector<std::shared_ptr<const OsgtArray>> attributes_;
};

}  // namespace hes::osgt
