// SPDX-License-Identifier: Apache-2.0
// An allocator for the solver's large arrays (internal header) that asks the kernel for
// transparent huge pages (2 MiB) where it grants them on request (THP "madvise", Debian's
// default). Why: every solve allocates its hierarchy afresh, and on the project's VM a 4 KiB
// page fault costs about 10 us, so first-touching 100 MB of 4 KiB pages took 0.25 s of a
// 1.9 s solve at 1024^2 (docs/solver.md, "Memory"); huge pages also cut the TLB misses of
// the coarse levels' indirect loads. Small arrays are plain malloc blocks.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace ghpf::detail {

/// Arrays of at least this many bytes are aligned to, and rounded up to, huge pages.
inline constexpr std::size_t kLargeArrayBytes = std::size_t{4} << 20;
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

template <class T>
struct LargePageAllocator {
  using value_type = T;

  LargePageAllocator() noexcept = default;
  template <class U>
  explicit LargePageAllocator(const LargePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    static_assert(alignof(T) <= alignof(std::max_align_t));
    void* p = nullptr;
    if (bytes < kLargeArrayBytes) {
      p = std::malloc(bytes == 0 ? 1 : bytes);
    } else {
      const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
      p = std::aligned_alloc(kHugePageBytes, rounded);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
      // A hint only: where THP is off (or "never") the pages are ordinary ones.
      if (p != nullptr) madvise(p, rounded, MADV_HUGEPAGE);
#endif
    }
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<T*>(p);
  }

  // Both branches allocate with the C allocator, so one free() releases either.
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }

  template <class U>
  bool operator==(const LargePageAllocator<U>&) const noexcept {
    return true;
  }
};

/// A std::vector whose large buffers sit on huge pages.
template <class T>
using LargeVector = std::vector<T, LargePageAllocator<T>>;

}  // namespace ghpf::detail
