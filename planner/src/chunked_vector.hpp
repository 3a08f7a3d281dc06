#pragma once
// A growing array that never moves what it holds: elements live in chunks of
// 2^ChunkBits, one more allocated each time the last is full, and are built in
// place as they are pushed. A std::vector's doubling moves every element; for the
// Accelerated RRT*'s tree, whose nodes are 160 bytes with a vector of children
// each, those moves were an eighth of the slowest plans of TPCAP Case4 (80,000
// nodes; docs/planner.md, "Scaling"). Chunks of 2 MB or more are asked for in
// huge pages (huge_page_allocator.hpp). push_back, index and size only.
#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "huge_page_allocator.hpp"

namespace parkstack::planner::detail {

template <typename T, int ChunkBits = 10>
class ChunkedVector {
 public:
  ChunkedVector() = default;
  ChunkedVector(const ChunkedVector&) = delete;
  ChunkedVector& operator=(const ChunkedVector&) = delete;
  ~ChunkedVector() {
    for (std::size_t i = 0; i < size_; ++i) std::destroy_at(&(*this)[i]);
    for (T* chunk : chunks_) HugePageAllocator<T>{}.deallocate(chunk, kChunk);
  }

  T& operator[](std::size_t i) { return chunks_[i >> ChunkBits][i & kMask]; }
  const T& operator[](std::size_t i) const { return chunks_[i >> ChunkBits][i & kMask]; }
  std::size_t size() const { return size_; }
  /// References to the elements stay valid as it grows.
  void push_back(T value) {
    if ((size_ >> ChunkBits) == chunks_.size()) {
      chunks_.reserve(chunks_.size() + 1);  // so that the push below cannot throw and leak the chunk
      chunks_.push_back(HugePageAllocator<T>{}.allocate(kChunk));
    }
    ::new (static_cast<void*>(&chunks_[size_ >> ChunkBits][size_ & kMask])) T(std::move(value));
    ++size_;
  }

 private:
  static constexpr std::size_t kChunk = std::size_t{1} << ChunkBits, kMask = kChunk - 1;
  std::vector<T*> chunks_;  // each holds kChunk elements' room; those below size_ are built
  std::size_t size_ = 0;
};

}  // namespace parkstack::planner::detail
