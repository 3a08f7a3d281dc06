#pragma once
// What is left of an experiment: the runs a results file already holds (one
// record a key, a torn last line cut off and redone) and those it does not; and
// which runs to look at first when a person reads the results.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "parkstack/runner/matrix.hpp"
#include "parkstack/runner/results.hpp"

namespace parkstack::runner {

struct Resume {
  std::vector<RunRecord> done;      // the records of `runs` found, the first of each key
  std::vector<PlannedRun> pending;  // the runs without one, in matrix order
};

/// Reads `results` (none when the path is empty or the file does not exist) against the runs asked for.
Resume resume(const std::vector<PlannedRun>& runs, const std::filesystem::path& results);

/// The closed-loop runs (mode run) to look at first, at most n: the failures, then the costliest.
std::vector<RunRecord> worst_runs(const std::vector<RunRecord>& records, std::size_t n);

}  // namespace parkstack::runner
