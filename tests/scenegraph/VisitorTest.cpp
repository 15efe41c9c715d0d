#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sg/core/ConstVisitor.h"
#include "sg/core/Visitor.h"
#include "sg/nodes/Camera.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"

namespace {

// Overrides only Group: must still be called for every subclass of Group.
class GroupNames : public sg::ConstVisitor {
 public:
  using sg::ConstVisitor::apply;
  using sg::ConstVisitor::ConstVisitor;
  void apply(const sg::Group& group) override {
    names.push_back(group.name);
    traverse(group);
  }
  void apply(const sg::Node& node) override { leaves.push_back(node.name); }
  std::vector<std::string> names;
  std::vector<std::string> leaves;
};

sg::ref_ptr<sg::Group> makeScene() {
  auto root = sg::Group::create();
  root->name = "root";
  auto transform = sg::Transform::create();
  transform->name = "transform";
  auto sw = sg::Switch::create();
  sw->name = "switch";
  auto on = sg::Geometry::create();
  on->name = "on";
  auto off = sg::Geometry::create();
  off->name = "off";
  sw->addChild(on, true);
  sw->addChild(off, false);
  auto haptic = sg::HapticNode::create();
  haptic->name = "haptic";
  auto camera = sg::Camera::create();
  camera->name = "camera";
  transform->addChild(sw);
  root->addChild(transform);
  root->addChild(haptic);
  root->addChild(camera);
  return root;
}

TEST(Visitor, FallsBackToBaseClassOverloads) {
  auto scene = makeScene();
  GroupNames visitor(sg::TraversalMode::AllChildren);
  scene->accept(visitor);
  EXPECT_EQ(visitor.names,
            (std::vector<std::string>{"root", "transform", "switch", "haptic", "camera"}));
  EXPECT_EQ(visitor.leaves, (std::vector<std::string>{"on", "off"}));
}

TEST(Visitor, ActiveChildrenSkipsSwitchedOffChildren) {
  auto scene = makeScene();
  GroupNames visitor(sg::TraversalMode::ActiveChildren);
  scene->accept(visitor);
  EXPECT_EQ(visitor.leaves, (std::vector<std::string>{"on"}));
}

TEST(Visitor, TraversalIsExplicit) {
  // A visitor whose apply(Group&) does not call traverse sees only the root.
  class RootOnly : public sg::Visitor {
   public:
    using sg::Visitor::apply;
    void apply(sg::Group&) override { ++groups; }
    void apply(sg::Geometry&) override { ++geometries; }
    int groups = 0;
    int geometries = 0;
  } visitor;
  auto scene = makeScene();
  scene->accept(visitor);
  EXPECT_EQ(visitor.groups, 1);
  EXPECT_EQ(visitor.geometries, 0);
}

TEST(Visitor, MutatingVisitorChangesNodes) {
  class Renamer : public sg::Visitor {
   public:
    using sg::Visitor::apply;
    void apply(sg::Group& group) override {
      group.name += "!";
      traverse(group);
    }
    void apply(sg::Transform& transform) override {
      transform.matrix[3][0] = 5.0;
      apply(static_cast<sg::Group&>(transform));
    }
  } visitor;
  auto scene = makeScene();
  scene->accept(visitor);
  EXPECT_EQ(scene->name, "root!");
  auto* transform = dynamic_cast<sg::Transform*>(scene->children[0].get());
  ASSERT_NE(transform, nullptr);
  EXPECT_EQ(transform->name, "transform!");
  EXPECT_DOUBLE_EQ(transform->matrix[3][0], 5.0);
}

}  // namespace
