#pragma once

#include <glm/glm.hpp>

#include "sg/core/ref_ptr.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"

namespace hes {

// What the viewer draws of the haptic tip, as scene-graph nodes: a small sphere where the proxy
// is (on the surface in contact, with the device's tip otherwise) and an arrow along the force the
// device pushes back with, its length growing with the force. Drawn with the default shader.
class HapticCursor {
 public:
  // `tipRadius` in scene units; `unitsPerNewton` the arrow's length per newton of force.
  HapticCursor(double tipRadius, double unitsPerNewton);

  sg::Node& node() { return *root_; }
  // The proxy's position and the force on the user's hand (scene frame); no arrow below 1 mN.
  void update(const glm::dvec3& proxy, const glm::dvec3& forceN, bool contact);

 private:
  sg::ref_ptr<sg::Group> root_;
  sg::ref_ptr<sg::Transform> tip_;
  sg::ref_ptr<sg::Switch> arrowSwitch_;
  sg::ref_ptr<sg::Transform> arrow_;
  sg::ref_ptr<sg::Geometry> tipGeometry_;
  double tipRadius_;
  double unitsPerNewton_;
  bool contact_ = false;
};

}  // namespace hes
