#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "TestShapes.h"
#include "render/DrawListVisitor.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"

namespace {

using hes::render::DrawList;

TEST(DrawListVisitor, AccumulatesTransformsAndWorldBound) {
  auto outer = sg::Transform::create();
  outer->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(10, 0, 0));
  auto inner = sg::Transform::create();
  inner->matrix = glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));
  inner->addChild(hes_test::makeSphere(1.0));
  outer->addChild(inner);

  DrawList list;
  hes::render::buildDrawList(*outer, list);
  ASSERT_EQ(list.items.size(), 1u);
  const glm::dvec4 p = list.items[0].matrix * glm::dvec4(1, 0, 0, 1);
  EXPECT_DOUBLE_EQ(p.x, 12.0);
  EXPECT_NEAR(list.bound.center().x, 10.0, 1e-9);
  EXPECT_NEAR(list.bound.max.x, 12.0, 1e-6);
}

TEST(DrawListVisitor, HonoursSwitchesAndNodeMasks) {
  auto root = sg::Group::create();
  auto sw = sg::Switch::create();
  auto on = hes_test::makeSphere(1.0);
  auto off = hes_test::makeSphere(1.0);
  sw->addChild(on, true);
  sw->addChild(off, false);
  root->addChild(sw);
  auto masked = hes_test::makeSphere(1.0);
  masked->nodeMask = 0x2;
  root->addChild(masked);

  DrawList list;
  hes::render::buildDrawList(*root, list);
  ASSERT_EQ(list.items.size(), 2u);
  EXPECT_EQ(list.items[0].geometry, on.get());
  EXPECT_EQ(list.items[1].geometry, masked.get());

  hes::render::buildDrawList(*root, list, 0x1);  // the mask shares no bit with 0x2
  ASSERT_EQ(list.items.size(), 1u);
  EXPECT_EQ(list.items[0].geometry, on.get());

  auto group = sg::Group::create();
  group->nodeMask = 0;
  group->addChild(hes_test::makeSphere(1.0));
  hes::render::buildDrawList(*group, list);
  EXPECT_TRUE(list.items.empty()) << "a hidden group hides its subtree";
}

TEST(DrawListVisitor, NearestStateWinsPerProgramTextureAndUniform) {
  auto root = sg::Group::create();
  sg::StateSet& top = root->getOrCreateStateSet();
  top.program.name = "top";
  top.program.shaders = {{sg::ShaderStage::Vertex, "top.vert", ""}};
  top.textures[0].image = hes_test::makeChecker(8, 2);
  top.textures[1].image = hes_test::makeChecker(8, 4);
  top.setUniform("shared", 1.0f);
  top.setUniform("onlyTop", 5);

  auto child = sg::Group::create();
  sg::StateSet& below = child->getOrCreateStateSet();
  below.textures[0].image = hes_test::makeChecker(8, 8);
  below.setUniform("shared", 2.0f);
  auto overridden = hes_test::makeSphere(1.0);
  child->addChild(overridden);
  root->addChild(child);
  auto inherits = hes_test::makeSphere(1.0);
  root->addChild(inherits);

  DrawList list;
  hes::render::buildDrawList(*root, list);
  ASSERT_EQ(list.items.size(), 2u);
  const auto& deep = list.states[list.items[0].state];
  EXPECT_EQ(deep.program, &top.program);
  EXPECT_EQ(deep.textures.at(0), &below.textures.at(0));
  EXPECT_EQ(deep.textures.at(1), &top.textures.at(1));
  ASSERT_EQ(deep.uniforms.size(), 2u);
  for (const sg::Uniform* u : deep.uniforms) {
    if (u->name == "shared")
      EXPECT_EQ(std::get<float>(u->value), 2.0f);
    else
      EXPECT_EQ(u->name, "onlyTop");
  }
  const auto& shallow = list.states[list.items[1].state];
  EXPECT_EQ(shallow.textures.at(0), &top.textures.at(0));
  EXPECT_EQ(std::get<float>(top.findUniform("shared")->value), 1.0f);
}

TEST(DrawListVisitor, NoStateMeansTheDefaultProgram) {
  auto sphere = hes_test::makeSphere(1.0);
  DrawList list;
  hes::render::buildDrawList(*sphere, list);
  ASSERT_EQ(list.items.size(), 1u);
  EXPECT_EQ(list.items[0].state, 0u);
  EXPECT_EQ(list.states[0].program, nullptr);
  EXPECT_TRUE(list.states[0].textures.empty());
}

}  // namespace
