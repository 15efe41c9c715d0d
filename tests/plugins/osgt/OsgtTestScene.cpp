#include "OsgtTestScene.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <typeinfo>

#include "sg/nodes/Camera.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"
#include "sg/state/StateSet.h"

namespace hes_test {

namespace {

sg::ref_ptr<sg::Geometry> makeMesh() {
  auto mesh = sg::Geometry::create();
  mesh->name = "mesh";
  // Values that only a shortest-round-trip float format brings back exactly.
  mesh->vertices = {{0.1f, 1.0f / 3.0f, -2.5e-7f},
                    {12345.678f, -0.0f, 1e-30f},
                    {3.4e38f, 2.0f / 7.0f, 0.3f},
                    {-1.0f, 2.5e-38f, 7.0f}};
  mesh->normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0.6f, 0.8f, 0}};
  mesh->colors = {{0.25f, 0.5f, 0.75f, 1.0f}};
  mesh->colorBinding = sg::Binding::Overall;
  mesh->tangents = {{1, 0, 0, 1}, {1, 0, 0, -1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
  mesh->texCoords = {
      {{0, 0}, {1, 0}, {1, 1}, {0.123456789f, 0.987654321f}}, {}, {{2, 2}, {3, 2}, {3, 3}, {2, 3}}};
  mesh->primitives.push_back(
      sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {0, 1, 2, 0, 2, 3}));
  mesh->primitives.push_back(sg::PrimitiveSet::arrays(sg::PrimitiveMode::TriangleStrip, 1, 3));
  mesh->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Lines, {3, 0}));
  mesh->dirty();
  return mesh;
}

sg::ref_ptr<sg::Geometry> makePoints() {
  auto points = sg::Geometry::create();
  points->name = "points";
  points->nodeMask = 0x10;
  points->vertices = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}};
  points->normals = {{0, 0, 1}};
  points->normalBinding = sg::Binding::Overall;
  points->colors = {{1, 0, 0, 1}, {0, 1, 0, 0.5f}};
  points->colorBinding = sg::Binding::PerPrimitiveSet;
  for (auto mode : {sg::PrimitiveMode::Points, sg::PrimitiveMode::LineLoop})
    points->primitives.push_back(sg::PrimitiveSet::arrays(mode, 0, 5));
  for (auto mode :
       {sg::PrimitiveMode::LineStrip, sg::PrimitiveMode::TriangleFan, sg::PrimitiveMode::Quads,
        sg::PrimitiveMode::QuadStrip, sg::PrimitiveMode::Polygon})
    points->primitives.push_back(sg::PrimitiveSet::elements(mode, {0, 1, 2, 3}));
  points->colors.resize(points->primitives.size(), glm::vec4(0.5f));
  points->dirty();
  return points;
}

sg::ref_ptr<sg::StateSet> makeState() {
  auto state = sg::StateSet::create();
  state->program.name = "cook \"torrance\"";
  state->program.shaders.push_back(
      {sg::ShaderStage::Vertex, "liver.vert",
       "#version 330 core\n// a \"quoted\" comment with a \\ backslash\n\tvoid main() {}\n"});
  state->program.shaders.push_back({sg::ShaderStage::Fragment, "", "void main() {}\n\n"});
  state->program.shaders.push_back({sg::ShaderStage::Geometry, "by-name-only.geom", ""});
  auto image = sg::Image::create();
  image->fileName = "liver texture.ppm";
  sg::Texture color;
  color.image = image;
  color.wrapS = sg::Wrap::ClampToEdge;
  color.wrapT = sg::Wrap::MirroredRepeat;
  color.wrapR = sg::Wrap::ClampToBorder;
  color.minFilter = sg::Filter::NearestMipmapLinear;
  color.magFilter = sg::Filter::Nearest;
  state->textures[0] = color;
  sg::Texture normals;
  normals.image = image;  // the same image object on two units
  normals.minFilter = sg::Filter::LinearMipmapNearest;
  state->textures[2] = normals;
  state->setUniform("useNormalMap", true);
  state->setUniform("lightCount", 8);
  state->setUniform("roughness", 0.03f);
  state->setUniform("uvScale", glm::vec2(0.5f, 1.0f / 3.0f));
  state->setUniform("tint", glm::vec3(0.9f, 0.1f, 0.2f));
  state->setUniform("fresnel", glm::vec4(0.09f, 0.25f, 1e-8f, -4.0f));
  state->setUniform("normalMatrix", glm::mat3(1, 2, 3, 4, 5, 6, 7, 8, 9.5f));
  state->setUniform("model", glm::mat4(glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3))));
  state->faceCulling = sg::FaceCulling::Front;
  return state;
}

}  // namespace

sg::ref_ptr<sg::Group> makeOsgtTestScene() {
  auto root = sg::Group::create();
  root->name = "root";
  auto state = makeState();
  root->stateSet = state;

  auto mesh = makeMesh();
  auto haptic = sg::HapticNode::create();
  haptic->name = "liver";
  haptic->material = {7.5, 0.45, 0.2};
  haptic->addChild(mesh);
  root->addChild(haptic);

  auto transform = sg::Transform::create();
  transform->name = "moved";
  transform->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(1.5, -2.0, 0.1 + 0.2)) *
                      glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(1.0, 2.0, 3.0)) *
                      glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 1.0, 2.0));
  transform->addChild(mesh);
  transform->getOrCreateStateSet().faceCulling = sg::FaceCulling::Off;  // a mode, no attribute
  root->addChild(transform);

  auto sw = sg::Switch::create();
  sw->name = "choice";
  sw->getOrCreateStateSet().faceCulling = sg::FaceCulling::Back;  // OSG leaves BACK unwritten
  auto off = sg::Group::create();
  off->name = "off";
  off->getOrCreateStateSet().faceCulling = sg::FaceCulling::FrontAndBack;
  sw->addChild(off, false);
  sw->addChild(mesh, true);
  auto leaf = sg::Node::create();
  leaf->name = "leaf\nwith a newline";
  leaf->nodeMask = 0x2;
  sw->addChild(leaf, true);
  root->addChild(sw);

  auto camera = sg::Camera::create();
  camera->name = "camera";
  camera->viewMatrix = glm::lookAt(glm::dvec3(0, -300, 50), glm::dvec3(0), glm::dvec3(0, 0, 1));
  camera->projectionMatrix = glm::perspective(0.7, 16.0 / 9.0, 1.0, 1000.0);
  camera->viewport = {0, 0, 640, 480};
  camera->clearColor = {0.1f, 0.2f, 0.3f, 1.0f};
  auto lit = sg::Group::create();
  lit->name = "lit";
  lit->stateSet = state;  // shared with the root
  lit->addChild(makePoints());
  camera->addChild(lit);
  root->addChild(camera);
  return root;
}

namespace {

class SceneComparer {
 public:
  void compare(const sg::Node& e, const sg::Node& a, const std::string& path) {
    SCOPED_TRACE(path);
    ASSERT_EQ(typeid(e), typeid(a));
    if (auto it = seen_.find(&e); it != seen_.end()) {
      EXPECT_EQ(it->second, &a) << "a node shared in the original is not shared in the copy";
      return;
    }
    seen_[&e] = &a;
    EXPECT_EQ(e.name, a.name);
    EXPECT_EQ(e.nodeMask, a.nodeMask);
    compareState(e.stateSet.get(), a.stateSet.get());
    if (auto* eg = dynamic_cast<const sg::Geometry*>(&e))
      compareGeometry(*eg, static_cast<const sg::Geometry&>(a));
    if (auto* et = dynamic_cast<const sg::Transform*>(&e)) {
      EXPECT_EQ(et->matrix, static_cast<const sg::Transform&>(a).matrix);
    }
    if (auto* eh = dynamic_cast<const sg::HapticNode*>(&e)) {
      const auto& am = static_cast<const sg::HapticNode&>(a).material;
      EXPECT_EQ(eh->material.youngsModulusKPa, am.youngsModulusKPa);
      EXPECT_EQ(eh->material.poissonRatio, am.poissonRatio);
      EXPECT_EQ(eh->material.damping, am.damping);
    }
    if (auto* ec = dynamic_cast<const sg::Camera*>(&e)) {
      const auto& ac = static_cast<const sg::Camera&>(a);
      EXPECT_EQ(ec->viewMatrix, ac.viewMatrix);
      EXPECT_EQ(ec->projectionMatrix, ac.projectionMatrix);
      EXPECT_EQ(ec->viewport, ac.viewport);
      EXPECT_EQ(ec->clearColor, ac.clearColor);
    }
    if (auto* eg = dynamic_cast<const sg::Group*>(&e)) {
      const auto& ag = static_cast<const sg::Group&>(a);
      ASSERT_EQ(eg->children.size(), ag.children.size());
      auto* es = dynamic_cast<const sg::Switch*>(&e);
      for (std::size_t i = 0; i < eg->children.size(); ++i) {
        if (es) {
          EXPECT_EQ(es->childEnabled(i), static_cast<const sg::Switch&>(a).childEnabled(i));
        }
        compare(*eg->children[i], *ag.children[i], path + "/" + eg->children[i]->name);
      }
    }
  }

 private:
  void compareGeometry(const sg::Geometry& e, const sg::Geometry& a) {
    EXPECT_EQ(e.vertices, a.vertices);
    EXPECT_EQ(e.normals, a.normals);
    if (!e.normals.empty()) {
      EXPECT_EQ(e.normalBinding, a.normalBinding);
    }
    EXPECT_EQ(e.colors, a.colors);
    if (!e.colors.empty()) {
      EXPECT_EQ(e.colorBinding, a.colorBinding);
    }
    EXPECT_EQ(e.tangents, a.tangents);
    EXPECT_EQ(e.texCoords, a.texCoords);
    ASSERT_EQ(e.primitives.size(), a.primitives.size());
    for (std::size_t i = 0; i < e.primitives.size(); ++i) {
      SCOPED_TRACE("primitive set " + std::to_string(i));
      EXPECT_EQ(e.primitives[i].mode, a.primitives[i].mode);
      EXPECT_EQ(e.primitives[i].indices, a.primitives[i].indices);
      EXPECT_EQ(e.primitives[i].first, a.primitives[i].first);
      EXPECT_EQ(e.primitives[i].count, a.primitives[i].count);
    }
  }

  void compareState(const sg::StateSet* e, const sg::StateSet* a) {
    ASSERT_EQ(e == nullptr, a == nullptr);
    if (!e) return;
    if (auto it = seenState_.find(e); it != seenState_.end()) {
      EXPECT_EQ(it->second, a) << "a state set shared in the original is not shared in the copy";
      return;
    }
    seenState_[e] = a;
    EXPECT_EQ(e->faceCulling, a->faceCulling);
    EXPECT_EQ(e->program.name, a->program.name);
    ASSERT_EQ(e->program.shaders.size(), a->program.shaders.size());
    for (std::size_t i = 0; i < e->program.shaders.size(); ++i) {
      EXPECT_EQ(e->program.shaders[i].stage, a->program.shaders[i].stage);
      EXPECT_EQ(e->program.shaders[i].name, a->program.shaders[i].name);
      EXPECT_EQ(e->program.shaders[i].source, a->program.shaders[i].source);
    }
    ASSERT_EQ(e->textures.size(), a->textures.size());
    for (const auto& [unit, et] : e->textures) {
      SCOPED_TRACE("texture unit " + std::to_string(unit));
      ASSERT_TRUE(a->textures.count(unit));
      const sg::Texture& at = a->textures.at(unit);
      EXPECT_EQ(et.wrapS, at.wrapS);
      EXPECT_EQ(et.wrapT, at.wrapT);
      EXPECT_EQ(et.wrapR, at.wrapR);
      EXPECT_EQ(et.minFilter, at.minFilter);
      EXPECT_EQ(et.magFilter, at.magFilter);
      ASSERT_EQ(et.image == nullptr, at.image == nullptr);
      if (!et.image) continue;
      EXPECT_EQ(et.image->fileName, at.image->fileName);
      if (auto it = seenImage_.find(et.image.get()); it != seenImage_.end()) {
        EXPECT_EQ(it->second, at.image.get()) << "a shared image is no longer shared";
      }
      seenImage_[et.image.get()] = at.image.get();
    }
    ASSERT_EQ(e->uniforms.size(), a->uniforms.size());
    for (std::size_t i = 0; i < e->uniforms.size(); ++i) {
      EXPECT_EQ(e->uniforms[i].name, a->uniforms[i].name);
      EXPECT_TRUE(e->uniforms[i].value == a->uniforms[i].value)
          << "uniform " << e->uniforms[i].name << " differs";
    }
  }

  std::map<const sg::Node*, const sg::Node*> seen_;
  std::map<const sg::StateSet*, const sg::StateSet*> seenState_;
  std::map<const sg::Image*, const sg::Image*> seenImage_;
};

}  // namespace

void expectSameScene(const sg::Node& expected, const sg::Node& actual) {
  SceneComparer().compare(expected, actual, expected.name);
}

}  // namespace hes_test
