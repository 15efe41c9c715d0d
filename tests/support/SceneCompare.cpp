#include "hes_test/SceneCompare.h"

#include "sg/core/ConstVisitor.h"
#include "sg/nodes/Group.h"

namespace hes_test {

namespace {
class GeometryCollector : public sg::ConstVisitor {
 public:
  GeometryCollector() : sg::ConstVisitor(sg::TraversalMode::AllChildren) {}
  using sg::ConstVisitor::apply;
  void apply(const sg::Group& group) override { traverse(group); }
  void apply(const sg::Geometry& geometry) override {
    found.push_back(sg::ref_ptr<sg::Geometry>(const_cast<sg::Geometry*>(&geometry)));
  }
  std::vector<sg::ref_ptr<sg::Geometry>> found;
};
}  // namespace

std::vector<sg::ref_ptr<sg::Geometry>> collectGeometries(const sg::ref_ptr<sg::Node>& root) {
  GeometryCollector collector;
  if (root) root->accept(collector);
  return collector.found;
}

}  // namespace hes_test
