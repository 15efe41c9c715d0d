#include "HapticCursor.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

#include "sg/nodes/Geometry.h"

namespace hes {
namespace {

const glm::vec4 kFreeColour(0.85f, 0.85f, 0.9f, 1.0f);
const glm::vec4 kContactColour(0.3f, 0.8f, 1.0f, 1.0f);
const glm::vec4 kArrowColour(1.0f, 0.85f, 0.2f, 1.0f);

sg::ref_ptr<sg::Geometry> sphere(double radius, glm::vec4 colour) {
  auto g = sg::Geometry::create();
  g->name = "haptic tip";
  constexpr int kSlices = 24, kStacks = 12;
  for (int j = 0; j <= kStacks; ++j) {
    const double theta = std::numbers::pi * j / kStacks;
    for (int i = 0; i <= kSlices; ++i) {
      const double phi = 2.0 * std::numbers::pi * i / kSlices;
      const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                         std::cos(theta));
      g->vertices.emplace_back(n * radius);
      g->normals.emplace_back(n);
    }
  }
  std::vector<std::uint32_t> indices;
  const auto at = [](int i, int j) { return std::uint32_t(j * (kSlices + 1) + i); };
  for (int j = 0; j < kStacks; ++j)
    for (int i = 0; i < kSlices; ++i) {
      indices.insert(indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      indices.insert(indices.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  g->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, indices));
  g->colors = {colour};
  g->colorBinding = sg::Binding::Overall;
  g->dirty();
  return g;
}

// A unit arrow along +z from the origin: a shaft of radius 0.04 to z = 0.75, a cone to z = 1.
sg::ref_ptr<sg::Geometry> arrow(glm::vec4 colour) {
  auto g = sg::Geometry::create();
  g->name = "haptic force";
  constexpr int kSides = 16;
  std::vector<std::uint32_t> indices;
  auto ring = [&](float radius, float z, float normalZ) {
    const std::uint32_t first = std::uint32_t(g->vertices.size());
    for (int i = 0; i <= kSides; ++i) {
      const float phi = 2.0f * std::numbers::pi_v<float> * float(i) / kSides;
      const glm::vec3 radial(std::cos(phi), std::sin(phi), 0.0f);
      g->vertices.emplace_back(radial * radius + glm::vec3(0, 0, z));
      g->normals.push_back(glm::normalize(radial + glm::vec3(0, 0, normalZ)));
    }
    return first;
  };
  auto band = [&](std::uint32_t a, std::uint32_t b) {
    for (std::uint32_t i = 0; i < kSides; ++i)
      indices.insert(indices.end(), {a + i, a + i + 1, b + i + 1, a + i, b + i + 1, b + i});
  };
  band(ring(0.04f, 0.0f, 0.0f), ring(0.04f, 0.75f, 0.0f));
  band(ring(0.12f, 0.75f, 0.45f), ring(0.0f, 1.0f, 0.45f));
  g->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, indices));
  g->colors = {colour};
  g->colorBinding = sg::Binding::Overall;
  g->dirty();
  return g;
}

}  // namespace

HapticCursor::HapticCursor(double tipRadius, double unitsPerNewton)
    : tipRadius_(tipRadius), unitsPerNewton_(unitsPerNewton) {
  root_ = sg::Group::create();
  root_->name = "haptic cursor";
  tip_ = sg::Transform::create();
  tipGeometry_ = sphere(tipRadius, kFreeColour);
  tip_->addChild(tipGeometry_);
  arrow_ = sg::Transform::create();
  arrow_->addChild(arrow(kArrowColour));
  arrowSwitch_ = sg::Switch::create();
  arrowSwitch_->addChild(arrow_, false);
  root_->addChild(tip_);
  root_->addChild(arrowSwitch_);
}

void HapticCursor::update(const glm::dvec3& proxy, const glm::dvec3& forceN, bool contact) {
  tip_->matrix = glm::translate(glm::dmat4(1.0), proxy);
  if (contact != contact_) {
    contact_ = contact;
    tipGeometry_->colors = {contact ? kContactColour : kFreeColour};
    tipGeometry_->dirty();
  }
  const double magnitude = glm::length(forceN);
  const bool show = magnitude > 1e-3;
  arrowSwitch_->values.assign(1, show);
  if (!show) return;
  // The arrow starts at the tip's surface and points where the force pushes the hand.
  const glm::dvec3 z = forceN / magnitude;
  const glm::dvec3 helper = std::abs(z.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
  const glm::dvec3 x = glm::normalize(glm::cross(helper, z));
  const glm::dvec3 y = glm::cross(z, x);
  const double length = std::max(magnitude * unitsPerNewton_, 2.0 * tipRadius_);
  const double width = std::max(tipRadius_ * 4.0, length * 0.25);
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(x * width, 0.0);
  m[1] = glm::dvec4(y * width, 0.0);
  m[2] = glm::dvec4(z * length, 0.0);
  m[3] = glm::dvec4(proxy + z * tipRadius_, 1.0);
  arrow_->matrix = m;
}

}  // namespace hes
