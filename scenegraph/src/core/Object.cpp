#include "sg/core/Object.h"

#include "sg/core/ConstVisitor.h"
#include "sg/core/Visitor.h"

namespace sg {

void Object::accept(Visitor& visitor) {
  visitor.apply(*this);
}
void Object::accept(ConstVisitor& visitor) const {
  visitor.apply(*this);
}

}  // namespace sg
