#pragma once
// A growing array that never moves what it holds: elements live in chunks of
// 2^ChunkBits, one more allocated each time the last is full. A std::vector's
// doubling moves every element; for the Accelerated RRT*'s tree, whose nodes
// are 170 bytes with a vector of children each, those moves were an eighth of
// the slowest plans of TPCAP Case4 (80,000 nodes; docs/planner.md, "Scaling").
// push_back, index and size only.
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace parkstack::planner::detail {

template <typename T, int ChunkBits = 10>
class ChunkedVector {
 public:
  T& operator[](std::size_t i) { return chunks_[i >> ChunkBits][i & kMask]; }
  const T& operator[](std::size_t i) const { return chunks_[i >> ChunkBits][i & kMask]; }
  std::size_t size() const { return size_; }
  /// References to the elements stay valid as it grows.
  void push_back(T value) {
    if ((size_ >> ChunkBits) == chunks_.size()) chunks_.push_back(std::make_unique<T[]>(kChunk));
    (*this)[size_] = std::move(value);
    ++size_;
  }

 private:
  static constexpr std::size_t kChunk = std::size_t{1} << ChunkBits, kMask = kChunk - 1;
  std::vector<std::unique_ptr<T[]>> chunks_;
  std::size_t size_ = 0;
};

}  // namespace parkstack::planner::detail
