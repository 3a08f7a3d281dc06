#pragma once
// Planners made of stages (the portfolio, the quality mode's Hybrid A* stage):
// the stages' work adds up, and one stage's path is the answer.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <functional>
#include <span>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"

namespace parkstack::planner::detail {

using StageClock = std::chrono::steady_clock;

/// The quality mode's Hybrid A* searches (its stage after the Accelerated RRT*, the
/// forward approach) are plain A*, not weighted as `--planner hybrid-astar` is: its
/// manoeuvres are what the closed loop's verdicts were measured on, and weighted,
/// the perpendicular bay's route changed so that the car was still moving when the
/// walker of walks_into_standing_car reached it (docs/planner.md, "Weighted A*").
inline constexpr double kQualitySearchWeight = 1.0;

inline double seconds_since(StageClock::time_point start) {
  return std::chrono::duration<double>(StageClock::now() - start).count();
}

/// Adds a stage's counters to the total; its first path counts when the total had none
/// (offset_s: when the stage started, after the start of the whole plan). The tree
/// size stays that of the stage whose path is kept.
inline void add_stage_work(PlanStats& total, const PlanStats& stage, double offset_s) {
  if (!total.time_to_first_path_s && stage.time_to_first_path_s)
    total.time_to_first_path_s = offset_s + *stage.time_to_first_path_s;
  total.iterations += stage.iterations;
  total.rs_solves += stage.rs_solves;
  total.collision_checks += stage.collision_checks;
  total.stopped_by_clock = total.stopped_by_clock || stage.stopped_by_clock;
}

/// The stage's path, status and tree become the answer; its work is added to the total's.
inline void take_stage(PlanResult& total, PlanResult stage, double offset_s) {
  PlanStats stats = total.stats;
  add_stage_work(stats, stage.stats, offset_s);
  stats.tree_size = stage.stats.tree_size;
  total = std::move(stage);
  total.stats = stats;
}

/// Runs every task once, on this thread and one more: each thread takes the next
/// task that none has taken, so that while one long task runs the other thread does
/// the rest. The tasks must share nothing they change. An exception of a task is
/// thrown here, after every task has ended. Where no thread can be started, this
/// thread runs them all, one after the other.
inline void run_on_two_threads(std::span<const std::function<void()>> tasks) {
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> failures(tasks.size());
  const auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < tasks.size();) {
      try {
        tasks[i]();
      } catch (...) {
        failures[i] = std::current_exception();
      }
    }
  };
  std::thread helper;
  try {
    helper = std::thread(work);
  } catch (const std::system_error&) {
    // No thread to be had (a process at its limit): the same plan, on this one.
  }
  work();
  if (helper.joinable()) helper.join();
  for (const auto& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

}  // namespace parkstack::planner::detail
