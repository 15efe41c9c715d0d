#pragma once

#include <cstdint>
#include <glm/glm.hpp>

#include "render/DrawList.h"
#include "sg/core/ConstVisitor.h"

namespace hes::render {

// Walks a scene into a DrawList: transforms accumulated, switches honoured (active children
// only), nodes whose mask shares no bit with the traversal mask skipped with their subtrees, and
// each state set merged over the state inherited from above.
class DrawListVisitor : public sg::ConstVisitor {
 public:
  explicit DrawListVisitor(DrawList& list, std::uint32_t traversalMask = 0xffffffffu);

  using sg::ConstVisitor::apply;
  void apply(const sg::Node& node) override;
  void apply(const sg::Group& group) override;
  void apply(const sg::Transform& transform) override;
  void apply(const sg::Geometry& geometry) override;

 private:
  // Pushes the node's state set; false when the mask hides the node.
  bool enter(const sg::Node& node, std::size_t& savedState);

  DrawList& list_;
  std::uint32_t traversalMask_;
  glm::dmat4 matrix_{1.0};
  std::size_t state_ = 0;
};

// The draw list of a whole scene (the list is cleared first).
void buildDrawList(const sg::Node& scene, DrawList& list,
                   std::uint32_t traversalMask = 0xffffffffu);

}  // namespace hes::render
