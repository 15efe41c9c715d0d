#pragma once

#include <atomic>
#include <cstdint>

namespace sg {

class Visitor;
class ConstVisitor;

// Base of everything shared through ref_ptr. The count is intrusive and atomic so that a
// ref_ptr can cross threads (the haptic servo holds snapshots) without a control block.
class Object {
 public:
  Object() = default;
  Object(const Object&) : refCount_(0) {}
  Object& operator=(const Object&) { return *this; }
  virtual ~Object() = default;

  void ref() const noexcept { refCount_.fetch_add(1, std::memory_order_relaxed); }
  void unref() const noexcept {
    if (refCount_.fetch_sub(1, std::memory_order_acq_rel) == 1) delete this;
  }
  // Drops a reference without deleting: for handing an object out of a factory.
  void unrefNoDelete() const noexcept { refCount_.fetch_sub(1, std::memory_order_acq_rel); }
  std::uint32_t referenceCount() const noexcept {
    return refCount_.load(std::memory_order_relaxed);
  }

  virtual void accept(Visitor& visitor);
  virtual void accept(ConstVisitor& visitor) const;

 private:
  mutable std::atomic<std::uint32_t> refCount_{0};
};

}  // namespace sg
