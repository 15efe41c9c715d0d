#pragma once

#include <utility>

#include "sg/core/ConstVisitor.h"
#include "sg/core/Visitor.h"
#include "sg/core/ref_ptr.h"

namespace sg {

// CRTP base in the manner of VulkanSceneGraph: gives every class `create(...)` and the double
// dispatch of `accept`, so a new node class cannot forget either.
template <class Parent, class Subclass>
class Inherit : public Parent {
 public:
  using Parent::Parent;

  template <typename... Args>
  static ref_ptr<Subclass> create(Args&&... args) {
    return ref_ptr<Subclass>(new Subclass(std::forward<Args>(args)...));
  }

  void accept(Visitor& visitor) override { visitor.apply(static_cast<Subclass&>(*this)); }
  void accept(ConstVisitor& visitor) const override {
    visitor.apply(static_cast<const Subclass&>(*this));
  }
};

}  // namespace sg
