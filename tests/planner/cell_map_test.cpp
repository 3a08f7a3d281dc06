// Hybrid A*'s cell map (planner/src/cell_map.hpp) against std::unordered_map, the
// oracle: the same keys found with the same values after every insert, overwrite
// and growth, with keys that collide in the hash's low bits and in its high bits.
#include <gtest/gtest.h>

#include <cstdint>
#include <unordered_map>

#include "cell_map.hpp"
#include "parkstack/core/random.hpp"

using namespace parkstack;

namespace {
struct Key {
  std::int64_t x, y;
  bool operator==(const Key&) const = default;
};
// Hashes that put many keys in the same slot, so that probing runs far.
struct LowBitsHash {
  std::size_t operator()(const Key& k) const { return static_cast<std::size_t>(k.x & 7); }
};
struct PlainHash {
  std::size_t operator()(const Key& k) const {
    return static_cast<std::size_t>(k.x) * 0x9e3779b97f4a7c15ULL ^ static_cast<std::size_t>(k.y);
  }
};
// A node id, as Hybrid A* stores; negative: an empty slot.
struct Id {
  std::int32_t v = -1;
  bool in_use() const { return v >= 0; }
};
struct OracleHash {
  std::size_t operator()(const Key& k) const { return std::hash<std::int64_t>{}(k.x * 1000003 + k.y); }
};

template <typename Hash>
void check_against_unordered_map(int operations, std::int64_t key_range) {
  planner::detail::CellMap<Key, Hash, Id> map(4);  // small: it must grow many times
  std::unordered_map<Key, std::int32_t, OracleHash> oracle;
  core::Rng rng(11);
  for (int i = 0; i < operations; ++i) {
    const Key k{static_cast<std::int64_t>(rng.next() % key_range) - key_range / 2,
                static_cast<std::int64_t>(rng.next() % key_range)};
    if (rng.next() % 3 != 0) {
      const auto v = static_cast<std::int32_t>(rng.next() % 1'000'000);
      map.assign(k, {v});
      oracle[k] = v;
    }
    const auto* got = map.find(k);
    const auto want = oracle.find(k);
    ASSERT_EQ(got != nullptr, want != oracle.end()) << "operation " << i;
    if (got) {
      ASSERT_EQ(got->v, want->second) << "operation " << i;
    }
  }
  ASSERT_EQ(map.size(), oracle.size());
  for (const auto& [k, v] : oracle) {
    const auto* got = map.find(k);
    ASSERT_NE(got, nullptr);
    EXPECT_EQ(got->v, v);
  }
}
}  // namespace

TEST(CellMap, AnswersAsUnorderedMap) { check_against_unordered_map<PlainHash>(200'000, 600); }

TEST(CellMap, AnswersAsUnorderedMapWhenMostKeysShareASlot) { check_against_unordered_map<LowBitsHash>(20'000, 200); }

TEST(CellMap, FindsNothingInAnEmptyMap) {
  const planner::detail::CellMap<Key, PlainHash, Id> map;
  EXPECT_EQ(map.find({0, 0}), nullptr);
  EXPECT_EQ(map.size(), 0U);
}
