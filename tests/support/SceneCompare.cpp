#include "hes_test/SceneCompare.h"

#include "sg/visitors/GeometryInstances.h"

namespace hes_test {

std::vector<sg::ref_ptr<sg::Geometry>> collectGeometries(const sg::ref_ptr<sg::Node>& root) {
  std::vector<sg::ref_ptr<sg::Geometry>> found;
  if (!root) return found;
  for (const auto& instance : sg::collectGeometryInstances(*root, sg::TraversalMode::AllChildren))
    found.emplace_back(const_cast<sg::Geometry*>(instance.geometry));
  return found;
}

}  // namespace hes_test
