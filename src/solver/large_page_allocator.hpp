// SPDX-License-Identifier: Apache-2.0
// An allocator for the solver's large arrays (internal header) that asks the kernel for
// transparent huge pages (2 MiB) where it grants them on request (THP "madvise", Debian's
// default). Why: every solve allocates its hierarchy afresh, and on the project's VM a 4 KiB
// page fault costs about 10 us, so first-touching 100 MB of 4 KiB pages took 0.25 s of a
// 1.9 s solve at 1024^2 (docs/solver.md, "Huge pages"); huge pages also cut the TLB misses of
// the coarse levels' indirect loads.
//
// Large arrays are mapped on their own (mmap, 2 MiB-aligned) and unmapped when freed, and only
// the whole 2 MiB pages inside an array are marked for huge pages, so an array never holds
// memory beyond its last 4 KiB page. Through glibc's aligned_alloc the same arrays raised the
// solve's peak by 22 bytes per cell at 2048^2 (heap blocks 2 MiB larger than asked for, and
// fragmentation between them), and rounding each array up to whole huge pages by 6 more.
// Small arrays are plain malloc blocks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace ghpf::detail {

/// Arrays of at least this many bytes get their own huge-page mapping. Under AddressSanitizer
/// none do: ASan checks malloc blocks, not mappings of our own, and the sanitizer tree is
/// there to check every array.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr std::size_t kLargeArrayBytes = static_cast<std::size_t>(-1);
#else
inline constexpr std::size_t kLargeArrayBytes = std::size_t{4} << 20;
#endif
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

namespace large_pages {

inline std::size_t page_rounded(std::size_t bytes) {
  constexpr std::size_t kPage = 4096;
  return (bytes + kPage - 1) / kPage * kPage;
}

inline void* map(std::size_t bytes) {
#if defined(__linux__)
  const std::size_t size = page_rounded(bytes);
  // Over-map by one huge page, then unmap what lies outside the aligned range.
  void* raw = mmap(nullptr, size + kHugePageBytes, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (start + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  if (aligned > start) munmap(raw, aligned - start);
  const std::uintptr_t end = start + size + kHugePageBytes;
  if (end > aligned + size) munmap(reinterpret_cast<void*>(aligned + size), end - aligned - size);
#if defined(MADV_HUGEPAGE)
  // A hint only (THP off or "never": ordinary pages). The partial last huge page is left out,
  // so it is faulted in 4 KiB pages and holds no more than the array needs.
  const std::size_t whole = bytes / kHugePageBytes * kHugePageBytes;
  if (whole > 0) madvise(reinterpret_cast<void*>(aligned), whole, MADV_HUGEPAGE);
#endif
  return reinterpret_cast<void*>(aligned);
#else
  void* p = std::aligned_alloc(kHugePageBytes,
                               (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes);
  if (p == nullptr) throw std::bad_alloc();
  return p;
#endif
}

inline void unmap(void* p, std::size_t bytes) noexcept {
#if defined(__linux__)
  munmap(p, page_rounded(bytes));
#else
  (void)bytes;
  std::free(p);
#endif
}

}  // namespace large_pages

template <class T>
struct LargePageAllocator {
  using value_type = T;

  LargePageAllocator() noexcept = default;
  template <class U>
  explicit LargePageAllocator(const LargePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    static_assert(alignof(T) <= alignof(std::max_align_t));
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= kLargeArrayBytes) return static_cast<T*>(large_pages::map(bytes));
    void* p = std::malloc(bytes == 0 ? 1 : bytes);
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= kLargeArrayBytes) {
      large_pages::unmap(p, bytes);
    } else {
      std::free(p);
    }
  }

  template <class U>
  bool operator==(const LargePageAllocator<U>&) const noexcept {
    return true;
  }
};

/// A std::vector whose large buffers sit on huge pages.
template <class T>
using LargeVector = std::vector<T, LargePageAllocator<T>>;

}  // namespace ghpf::detail
