#include "render/DrawListVisitor.h"

#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/Transform.h"

namespace hes::render {

DrawListVisitor::DrawListVisitor(DrawList& list, std::uint32_t traversalMask)
    : sg::ConstVisitor(sg::TraversalMode::ActiveChildren),
      list_(list),
      traversalMask_(traversalMask) {
  if (list_.states.empty()) list_.states.emplace_back();
}

bool DrawListVisitor::enter(const sg::Node& node, std::size_t& savedState) {
  savedState = state_;
  if ((node.nodeMask & traversalMask_) == 0) return false;
  if (node.stateSet && !node.stateSet->empty()) {
    list_.states.push_back(list_.states[state_].overriddenBy(*node.stateSet));
    state_ = list_.states.size() - 1;
  }
  return true;
}

void DrawListVisitor::apply(const sg::Node&) {}

void DrawListVisitor::apply(const sg::Group& group) {
  std::size_t saved = 0;
  if (enter(group, saved)) traverse(group);
  state_ = saved;
}

void DrawListVisitor::apply(const sg::Transform& transform) {
  std::size_t saved = 0;
  if (enter(transform, saved)) {
    const glm::dmat4 parent = matrix_;
    matrix_ = matrix_ * transform.matrix;
    traverse(transform);
    matrix_ = parent;
  }
  state_ = saved;
}

void DrawListVisitor::apply(const sg::Geometry& geometry) {
  std::size_t saved = 0;
  if (enter(geometry, saved) && !geometry.vertices.empty()) {
    list_.items.push_back(DrawItem{&geometry, matrix_, state_});
    const sg::BoundingBox& local = geometry.bound();
    if (local.valid()) {
      for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? local.max.x : local.min.x,
                           (corner & 2) ? local.max.y : local.min.y,
                           (corner & 4) ? local.max.z : local.min.z);
        list_.bound.expandBy(glm::dvec3(matrix_ * glm::dvec4(p, 1.0)));
      }
    }
  }
  state_ = saved;
}

void buildDrawList(const sg::Node& scene, DrawList& list, std::uint32_t traversalMask) {
  list.clear();
  DrawListVisitor visitor(list, traversalMask);
  scene.accept(visitor);
}

}  // namespace hes::render
