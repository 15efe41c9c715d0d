#pragma once

#include <cstddef>
#include <utility>

namespace sg {

// Intrusive smart pointer over sg::Object. Construction from a raw pointer is explicit so that
// ownership is taken on purpose, never by an implicit conversion.
template <class T>
class ref_ptr {
 public:
  using element_type = T;

  ref_ptr() noexcept = default;
  ref_ptr(std::nullptr_t) noexcept {}
  explicit ref_ptr(T* ptr) noexcept : ptr_(ptr) {
    if (ptr_) ptr_->ref();
  }
  ref_ptr(const ref_ptr& other) noexcept : ptr_(other.ptr_) {
    if (ptr_) ptr_->ref();
  }
  ref_ptr(ref_ptr&& other) noexcept : ptr_(std::exchange(other.ptr_, nullptr)) {}
  template <class R>
  ref_ptr(const ref_ptr<R>& other) noexcept : ptr_(other.get()) {
    if (ptr_) ptr_->ref();
  }
  ~ref_ptr() {
    if (ptr_) ptr_->unref();
  }

  ref_ptr& operator=(const ref_ptr& other) noexcept {
    ref_ptr(other).swap(*this);
    return *this;
  }
  ref_ptr& operator=(ref_ptr&& other) noexcept {
    ref_ptr(std::move(other)).swap(*this);
    return *this;
  }
  ref_ptr& operator=(std::nullptr_t) noexcept {
    ref_ptr().swap(*this);
    return *this;
  }

  void swap(ref_ptr& other) noexcept { std::swap(ptr_, other.ptr_); }
  T* get() const noexcept { return ptr_; }
  T& operator*() const noexcept { return *ptr_; }
  T* operator->() const noexcept { return ptr_; }
  explicit operator bool() const noexcept { return ptr_ != nullptr; }

  template <class R>
  ref_ptr<R> cast() const noexcept {
    return ref_ptr<R>(dynamic_cast<R*>(ptr_));
  }

  friend bool operator==(const ref_ptr& a, const ref_ptr& b) noexcept { return a.ptr_ == b.ptr_; }
  friend bool operator==(const ref_ptr& a, std::nullptr_t) noexcept { return a.ptr_ == nullptr; }

 private:
  T* ptr_ = nullptr;
};

}  // namespace sg
