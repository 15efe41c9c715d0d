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

// Mutating visitor. Each apply() defaults to the apply() of the base class, so a visitor that
// only overrides apply(Group&) still sees every Transform, Switch, Camera and HapticNode.
// Traversal is explicit: an override calls traverse() when it wants the children visited.
class Visitor {
 public:
  explicit Visitor(TraversalMode mode = TraversalMode::ActiveChildren) : traversalMode(mode) {}
  virtual ~Visitor() = default;

  virtual void apply(Object& object);
  virtual void apply(Node& node);
  virtual void apply(Group& group);
  virtual void apply(Transform& transform);
  virtual void apply(Switch& sw);
  virtual void apply(Camera& camera);
  virtual void apply(HapticNode& node);
  virtual void apply(Geometry& geometry);

  // Visits the children of a group; honours traversalMode for a Switch.
  void traverse(Group& group);

  TraversalMode traversalMode;
};

}  // namespace sg
