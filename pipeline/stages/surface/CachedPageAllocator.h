#pragma once

#include <sys/mman.h>
#include <tbb/scalable_allocator.h>

#include <cstddef>
#include <new>
#include <vector>

namespace hes::pipeline {

// Marching cubes' work buffers live for one extraction, and on the VM a fresh 4 KiB page costs
// about 11 us to fault in. TBB's allocator keeps freed blocks for the next extraction (glibc gives
// them back to the kernel), and buffers of `MinBytes` and up are aligned to 2 MiB and advised
// into large pages, so that a first extraction faults a few large pages rather than thousands of
// small ones (THP's "madvise" mode, Debian's default, honours the advice).
template <class T, std::size_t MinBytes = (std::size_t(256) << 10)>
struct CachedPageAllocator {
  using value_type = T;
  static constexpr std::size_t kPage = std::size_t(2) << 20;
  template <class U>
  struct rebind {
    using other = CachedPageAllocator<U, MinBytes>;
  };

  CachedPageAllocator() noexcept = default;
  template <class U>
  CachedPageAllocator(const CachedPageAllocator<U, MinBytes>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    void* p = nullptr;
    if (bytes < MinBytes) {
      p = scalable_malloc(bytes);
    } else {
      const std::size_t rounded = (bytes + kPage - 1) / kPage * kPage;
      p = scalable_aligned_malloc(rounded, kPage);
      if (p) ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: without it, small pages
    }
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < MinBytes)
      scalable_free(p);
    else
      scalable_aligned_free(p);
  }
  template <class U>
  bool operator==(const CachedPageAllocator<U, MinBytes>&) const noexcept {
    return true;
  }
};

template <class T>
using McBuffer = std::vector<T, CachedPageAllocator<T>>;

}  // namespace hes::pipeline
