#pragma once
// Progress on stderr while an experiment runs: done/total, runs per second,
// ETA, found % and pass % so far. A live line on a terminal; elsewhere a plain
// line every few seconds.
#include <chrono>
#include <cstdio>

#include "parkstack/runner/results.hpp"

namespace parkstack::runner {

class Progress {
 public:
  Progress(std::size_t total, std::size_t already_done, bool quiet, std::FILE* out = stderr);
  void add(const RunRecord& record);
  void finish();

 private:
  void print(bool final_line);

  std::size_t total_, done_ = 0, skipped_, found_ = 0, passed_ = 0, judged_ = 0;
  bool quiet_, live_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace parkstack::runner
