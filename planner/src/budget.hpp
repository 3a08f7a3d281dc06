#pragma once
// What one planner stage may spend: a deadline on the wall clock (a cap) and a
// count of its own iterations (the deterministic budget: closed_loop_budget.hpp).
// A planner made of stages hands each stage a Budget (a share of the time left,
// or the rest of it, with the stage's own count) instead of copying its options
// and rewriting their time budget.
#include <chrono>
#include <cstdint>
#include <optional>

#include "parkstack/planner/options.hpp"

namespace parkstack::planner::detail {

class Budget {
 public:
  using Clock = std::chrono::steady_clock;

  /// The whole plan's: options.time_budget_s from `start`, options.max_iterations.
  static Budget of(const PlannerOptions& options, Clock::time_point start) {
    return Budget(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.time_budget_s)),
                  options.max_iterations);
  }

  /// A stage that may take `fraction` of the time left now; the same count.
  Budget share(double fraction) const {
    const Clock::time_point now = Clock::now();
    if (deadline_ <= now) return *this;
    return Budget(now + std::chrono::duration_cast<Clock::duration>(fraction * (deadline_ - now)), iterations_);
  }
  /// A stage that may take what is left of the time; the same count.
  Budget rest() const { return *this; }
  /// The same time, with the stage's own count (none: the clock alone).
  Budget counting(std::optional<std::int64_t> iterations) const { return Budget(deadline_, iterations); }

  /// Whether a stage that has done `done` iterations may do another by its count.
  bool count_left(std::int64_t done) const { return !iterations_ || done < *iterations_; }
  /// Whether the deadline is still ahead.
  bool clock_left() const { return Clock::now() < deadline_; }
  const std::optional<std::int64_t>& iterations() const { return iterations_; }

 private:
  Budget(Clock::time_point deadline, std::optional<std::int64_t> iterations)
      : deadline_(deadline), iterations_(iterations) {}
  Clock::time_point deadline_;
  std::optional<std::int64_t> iterations_;
};

}  // namespace parkstack::planner::detail
