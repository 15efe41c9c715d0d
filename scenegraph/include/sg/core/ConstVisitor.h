#pragma once

#include "sg/core/TraversalMode.h"

namespace sg {

class Object;
class Node;
class Group;
class Transform;
class Switch;
class Camera;
class HapticNode;
class Geometry;

// Read-only visitor, the const twin of Visitor. Each apply() defaults to the apply() of the base
// class, so a visitor that only overrides apply(Group&) still sees every Transform, Switch, Camera
// and HapticNode. Traversal is explicit: an override calls traverse() when it wants the children
// visited.
class ConstVisitor {
 public:
  explicit ConstVisitor(TraversalMode mode = TraversalMode::ActiveChildren) : traversalMode(mode) {}
  virtual ~ConstVisitor() = default;

  virtual void apply(const Object& object);
  virtual void apply(const Node& node);
  virtual void apply(const Group& group);
  virtual void apply(const Transform& transform);
  virtual void apply(const Switch& sw);
  virtual void apply(const Camera& camera);
  virtual void apply(const HapticNode& node);
  virtual void apply(const Geometry& geometry);

  // Visits the children of a group; honours traversalMode for a Switch.
  void traverse(const Group& group);

  TraversalMode traversalMode;
};

}  // namespace sg
