#pragma once
// Runs an experiment's runs: in this process (jobs = 1) or in worker
// processes (OMPL's seed is process-global; a worker crash costs one run,
// recorded as status "crash", and the worker is replaced). Each record goes to
// `done` as soon as its run ends, in the parent process, in completion order.
#include <functional>
#include <vector>

#include "parkstack/runner/matrix.hpp"
#include "parkstack/runner/results.hpp"

namespace parkstack::runner {

/// One run through the pipeline (mode plan: planner::plan; mode run: stack::run).
RunRecord execute_run(const Matrix& matrix, const PlannedRun& run);

void run_all(const Matrix& matrix, const std::vector<PlannedRun>& runs, int jobs,
             const std::function<void(const RunRecord&)>& done);

}  // namespace parkstack::runner
