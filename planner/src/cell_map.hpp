#pragma once
// A map from search cells to what the search keeps of each (the best node's id,
// and its cost), open addressing with linear probing in one array: Hybrid A* asks
// it once or twice for every successor, where std::unordered_map's allocation per
// entry and pointer chase cost several per cent of the search (docs/planner.md,
// "Scaling"). Insert, find and prefetch only.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

#include "huge_page_allocator.hpp"

namespace parkstack::planner::detail {

/// Hash: a 64-bit hash of a Key (the slot is taken from its high bits).
/// Value: default-constructed, it is an empty slot's; `in_use()` says a stored one
/// is not (so a value need not carry a flag of its own).
template <typename Key, typename Hash, typename Value>
class CellMap {
 public:
  explicit CellMap(std::size_t expected = 1024) { rehash(std::bit_ceil(std::max<std::size_t>(16, 2 * expected))); }

  /// The value stored for key, or nullptr. Valid until the next assign.
  const Value* find(const Key& key) const {
    for (std::size_t i = slot_of(key);; i = (i + 1) & mask_) {
      if (!slots_[i].value.in_use()) return nullptr;
      if (slots_[i].key == key) return &slots_[i].value;
    }
  }
  Value* find(const Key& key) { return const_cast<Value*>(std::as_const(*this).find(key)); }
  /// Stores value (in use) for key, over any value stored before.
  void assign(const Key& key, const Value& value) {
    if (2 * (size_ + 1) > slots_.size()) rehash(2 * slots_.size());  // at most half full
    place(key, value);
  }
  /// Starts loading the cache line where a find of key begins: a caller that will
  /// ask of several keys asks the memory of all at once.
  void prefetch(const Key& key) const { __builtin_prefetch(&slots_[slot_of(key)]); }
  std::size_t size() const { return size_; }

 private:
  struct Slot {
    Key key{};
    Value value{};
  };

  std::size_t slot_of(const Key& key) const {
    // Fibonacci hashing on top of Hash: its high bits, well mixed, pick the slot.
    return static_cast<std::size_t>((static_cast<std::uint64_t>(Hash{}(key)) * 0x9e3779b97f4a7c15ULL) >> shift_);
  }
  void place(const Key& key, const Value& value) {
    std::size_t i = slot_of(key);
    while (slots_[i].value.in_use() && !(slots_[i].key == key)) i = (i + 1) & mask_;
    if (!slots_[i].value.in_use()) ++size_;
    slots_[i] = {key, value};
  }
  void rehash(std::size_t capacity) {
    std::vector<Slot, HugePageAllocator<Slot>> old(capacity);
    old.swap(slots_);
    mask_ = capacity - 1;
    shift_ = 64 - std::countr_zero(capacity);
    size_ = 0;
    for (const Slot& s : old)
      if (s.value.in_use()) place(s.key, s.value);
  }

  std::vector<Slot, HugePageAllocator<Slot>> slots_;  // key and value together: one cache line a probe
  std::size_t mask_ = 0, size_ = 0;
  int shift_ = 64;
};

}  // namespace parkstack::planner::detail
