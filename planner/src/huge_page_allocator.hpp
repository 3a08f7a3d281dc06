#pragma once
// An allocator that asks Linux for transparent huge pages (2 MB) for blocks of
// at least that size: Hybrid A*'s cell map on a car park is a 16 MB table read at
// random, where with 4 KB pages nearly every probe also missed the TLB, and every
// fresh page cost a fault (this machine's THP mode is "madvise": none unless asked).
// Smaller blocks, and systems without madvise, get plain operator new.
// A freed huge block is kept for the next search of the process (the pool below)
// instead of going back to Linux: a fresh one costs a fault and 2 MB of zeroing
// a page, a sixth of a car park's fine search (docs/planner.md, "The quality
// mode's stages on two threads").
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace parkstack::planner::detail {

/// Huge blocks freed and kept, at most kHugePoolBytes of them: a block of `bytes`
/// (a multiple of 2 MB) from the pool, or nullptr when none of that size is kept;
/// and one given back (freed when the pool is full). Safe from any thread.
inline constexpr std::size_t kHugePoolBytes = std::size_t{256} << 20;
void* take_huge_block(std::size_t bytes);
void give_huge_block(void* block, std::size_t bytes);

template <typename T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}  // rebinding, as std::allocator's

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= kHugePage) {
      const std::size_t rounded = rounded_to_huge_pages(bytes);
      if (void* kept = take_huge_block(rounded)) return static_cast<T*>(kept);
      void* p = std::aligned_alloc(kHugePage, rounded);
      if (!p) throw std::bad_alloc();
      madvise(p, rounded, MADV_HUGEPAGE);  // a hint: without it the pages are 4 KB, as before
      return static_cast<T*>(p);
    }
#endif
    return static_cast<T*>(::operator new(bytes));
  }
  void deallocate(T* p, std::size_t n) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n * sizeof(T) >= kHugePage) {
      give_huge_block(p, rounded_to_huge_pages(n * sizeof(T)));
      return;
    }
#else
    static_cast<void>(n);
#endif
    ::operator delete(p);  // unsized: clang offers the sized one only with -fsized-deallocation
  }
  static std::size_t rounded_to_huge_pages(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

}  // namespace parkstack::planner::detail
