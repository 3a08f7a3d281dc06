#include "parkstack/runner/resume.hpp"

#include <algorithm>
#include <set>

namespace parkstack::runner {

Resume resume(const std::vector<PlannedRun>& runs, const std::filesystem::path& results) {
  std::set<std::string> wanted;
  for (const auto& r : runs) wanted.insert(r.key());
  Resume out;
  std::set<std::string> done;
  if (!results.empty())
    for (auto& r : read_results(results, /*repair=*/true))
      if (wanted.count(r.key()) && done.insert(r.key()).second) out.done.push_back(std::move(r));
  for (const auto& r : runs)
    if (!done.count(r.key())) out.pending.push_back(r);
  return out;
}

std::vector<RunRecord> worst_runs(const std::vector<RunRecord>& records, std::size_t n) {
  std::vector<RunRecord> worst;
  for (const auto& r : records)
    if (r.mode == "run") worst.push_back(r);
  std::stable_sort(worst.begin(), worst.end(), [](const RunRecord& a, const RunRecord& b) {
    if (a.pass.value_or(false) != b.pass.value_or(false)) return !a.pass.value_or(false);
    return a.cost_m.value_or(1e300) > b.cost_m.value_or(1e300);
  });
  worst.resize(std::min(worst.size(), n));
  return worst;
}

}  // namespace parkstack::runner
