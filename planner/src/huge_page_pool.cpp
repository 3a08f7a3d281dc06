// The pool of huge_page_allocator.hpp: freed huge blocks kept for the next search.
#include <cstdlib>
#include <mutex>
#include <utility>
#include <vector>

#include "huge_page_allocator.hpp"

namespace parkstack::planner::detail {

namespace {
// The blocks kept, most recently freed last; their sizes add up to `bytes`. Never
// destroyed (a function-local leak), so that a block freed by a static's destructor
// at exit still finds the pool.
struct HugePool {
  std::mutex mutex;
  std::vector<std::pair<void*, std::size_t>> blocks;
  std::size_t bytes = 0;
};
HugePool& pool() {
  static HugePool* p = new HugePool;
  return *p;
}
}  // namespace

void* take_huge_block(std::size_t bytes) {
  HugePool& p = pool();
  const std::lock_guard lock(p.mutex);
  for (auto it = p.blocks.rbegin(); it != p.blocks.rend(); ++it) {
    if (it->second != bytes) continue;
    void* block = it->first;
    p.blocks.erase(std::next(it).base());
    p.bytes -= bytes;
    return block;
  }
  return nullptr;
}

void give_huge_block(void* block, std::size_t bytes) {
  HugePool& p = pool();
  {
    const std::lock_guard lock(p.mutex);
    if (p.bytes + bytes <= kHugePoolBytes) {
      p.blocks.emplace_back(block, bytes);
      p.bytes += bytes;
      return;
    }
  }
  std::free(block);
}

}  // namespace parkstack::planner::detail
