#pragma once
// A map from search cells to node ids, open addressing with linear probing in
// one array: Hybrid A* asks it once or twice for every successor, where
// std::unordered_map's allocation per entry and pointer chase cost several per
// cent of the search (docs/planner.md, "Scaling"). Insert and find only.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

namespace parkstack::planner::detail {

/// Hash: a 64-bit hash of a Key (the slot is taken from its high bits).
template <typename Key, typename Hash>
class CellMap {
 public:
  /// Node ids: never negative (-1 marks an empty slot).
  using Value = std::int32_t;

  explicit CellMap(std::size_t expected = 1024) { rehash(std::bit_ceil(std::max<std::size_t>(16, 2 * expected))); }

  /// The value stored for key, or nullptr.
  const Value* find(const Key& key) const {
    for (std::size_t i = slot_of(key);; i = (i + 1) & mask_) {
      if (slots_[i].value == kEmpty) return nullptr;
      if (slots_[i].key == key) return &slots_[i].value;
    }
  }
  /// Stores value (>= 0) for key, over any value stored before.
  void assign(const Key& key, Value value) {
    if (2 * (size_ + 1) > slots_.size()) rehash(2 * slots_.size());  // at most half full
    place(key, value);
  }
  std::size_t size() const { return size_; }

 private:
  static constexpr Value kEmpty = -1;
  struct Slot {
    Key key{};
    Value value = kEmpty;
  };

  std::size_t slot_of(const Key& key) const {
    // Fibonacci hashing on top of Hash: its high bits, well mixed, pick the slot.
    return static_cast<std::size_t>((static_cast<std::uint64_t>(Hash{}(key)) * 0x9e3779b97f4a7c15ULL) >> shift_);
  }
  void place(const Key& key, Value value) {
    std::size_t i = slot_of(key);
    while (slots_[i].value != kEmpty && !(slots_[i].key == key)) i = (i + 1) & mask_;
    if (slots_[i].value == kEmpty) ++size_;
    slots_[i] = {key, value};
  }
  void rehash(std::size_t capacity) {
    std::vector<Slot> old(capacity);
    old.swap(slots_);
    mask_ = capacity - 1;
    shift_ = 64 - std::countr_zero(capacity);
    size_ = 0;
    for (const Slot& s : old)
      if (s.value != kEmpty) place(s.key, s.value);
  }

  std::vector<Slot> slots_;  // key and value together: one cache line a probe
  std::size_t mask_ = 0, size_ = 0;
  int shift_ = 64;
};

}  // namespace parkstack::planner::detail
