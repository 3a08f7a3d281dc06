// planner/src/stages.hpp's run_on_two_threads (every task once, while a long one
// runs the other thread does the rest, a task's exception thrown after all have
// ended) and huge_page_allocator.hpp's pool of freed huge blocks.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "huge_page_allocator.hpp"
#include "stages.hpp"

using parkstack::planner::detail::HugePageAllocator;
using parkstack::planner::detail::run_on_two_threads;

TEST(RunOnTwoThreads, RunsEveryTaskOnceAndTheRestBesideALongOne) {
  std::array<std::atomic<int>, 7> runs{};
  std::vector<std::thread::id> ran_on(7);
  std::atomic<bool> long_task_done{false};
  std::vector<std::function<void()>> tasks;
  tasks.push_back([&] {
    // The first task waits until the six others are done: they can only finish
    // on the other thread (a minute at most, so that a failure does not hang).
    const auto others_done = [&] {
      int done = 0;
      for (std::size_t i = 1; i < runs.size(); ++i) done += runs[i];
      return done;
    };
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
    while (others_done() < 6 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
    runs[0] += 1;
    ran_on[0] = std::this_thread::get_id();
    long_task_done = true;
  });
  for (std::size_t i = 1; i < 7; ++i)
    tasks.push_back([&, i] {
      runs[i] += 1;
      ran_on[i] = std::this_thread::get_id();
    });
  run_on_two_threads(tasks);
  for (const auto& r : runs) EXPECT_EQ(r, 1);
  EXPECT_TRUE(long_task_done);
  for (std::size_t i = 1; i < 7; ++i) EXPECT_NE(ran_on[i], ran_on[0]) << i;
}

TEST(RunOnTwoThreads, ThrowsATasksErrorAfterTheOthersHaveRun) {
  int others = 0;
  const std::vector<std::function<void()>> tasks{[] { throw std::runtime_error("stage failed"); },
                                                 [&] { ++others; }, [&] { ++others; }};
  EXPECT_THROW(run_on_two_threads(tasks), std::runtime_error);
  EXPECT_EQ(others, 2);
}

TEST(HugePagePool, AFreedBlockIsTheNextOfItsSizeAndKeepsItsContents) {
#if !defined(__linux__) || !defined(MADV_HUGEPAGE)
  GTEST_SKIP() << "no huge pages asked for here, so none kept";
#endif
  HugePageAllocator<double> alloc;
  const std::size_t n = (std::size_t{3} << 20) / sizeof(double);  // 3 MB: a 4 MB block
  double* first = alloc.allocate(n);
  first[n - 1] = 42.0;
  alloc.deallocate(first, n);
  double* again = alloc.allocate(n);
  EXPECT_EQ(again, first) << "the kept block, not a fresh one";
  EXPECT_EQ(again[n - 1], 42.0) << "kept as it was: users build what they hold";
  double* second = alloc.allocate(n);  // none kept now: a fresh block
  EXPECT_NE(second, again);
  const std::size_t small = 1000;  // below 2 MB: operator new, never the pool
  double* p = alloc.allocate(small);
  alloc.deallocate(p, small);
  alloc.deallocate(second, n);
  alloc.deallocate(again, n);
}
