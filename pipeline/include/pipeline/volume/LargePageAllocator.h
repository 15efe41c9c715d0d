#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace hes::pipeline {

// An allocator that asks the kernel for 2 MiB pages for large buffers (madvise MADV_HUGEPAGE,
// which Debian's default "madvise" transparent-huge-page mode honours). A CT volume is a few
// hundred MiB: with 4 KiB pages, first touching it costs tens of thousands of page faults, and in
// a virtual machine those took as long as the segmentation itself (5.9 s -> 3.4 s on the
// 512 x 512 x 119 case). Small buffers go through operator new as usual.
//
// `MinBytes` is the smallest buffer that gets them: below 2 MiB a buffer takes a whole large page
// anyway, which pays for short-lived buffers of a few hundred kilobytes (one fault instead of a
// hundred) but would waste memory on long-lived ones.
template <class T, std::size_t MinBytes = (std::size_t(2) << 20)>
struct LargePageAllocator {
  using value_type = T;
  static constexpr std::size_t kPage = std::size_t(2) << 20;
  template <class U>
  struct rebind {
    using other = LargePageAllocator<U, MinBytes>;
  };

  LargePageAllocator() noexcept = default;
  template <class U>
  LargePageAllocator(const LargePageAllocator<U, MinBytes>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < MinBytes) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + kPage - 1) / kPage * kPage;
    void* p = std::aligned_alloc(kPage, rounded);
    if (!p) throw std::bad_alloc();
    ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: without it, ordinary pages
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < MinBytes)
      ::operator delete(p);
    else
      std::free(p);
  }
  template <class U>
  bool operator==(const LargePageAllocator<U, MinBytes>&) const noexcept {
    return true;
  }
};

// A vector for voxel data: large ones get large pages.
template <class T>
using VoxelBuffer = std::vector<T, LargePageAllocator<T>>;

}  // namespace hes::pipeline
