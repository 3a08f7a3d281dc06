#pragma once
// The runs of an experiment, each with its key: the scenario's SHA-256, the
// configuration's hash and the seed. The key is what resume, shards and merge
// go by: the same run gets the same key in every process and on every host.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "parkstack/runner/experiment.hpp"
#include "parkstack/stack/setup.hpp"

namespace parkstack::runner {

struct PlannedRun {
  std::size_t index = 0;          // in matrix order: scenario, then configuration, then seed
  std::size_t scenario = 0;       // into Experiment::scenarios
  std::size_t configuration = 0;  // into Experiment::configurations
  std::uint64_t seed = 0;
  std::string scenario_sha256;
  std::string config_hash;        // SHA-256 of the mode and every option in force but the seed
  std::string key() const;        // "<scenario sha256>:<config hash>:<seed>"
};

class Matrix {
 public:
  /// `overrides` is applied last to every run's configuration (the bench
  /// command's own flags); `override_flags` spells them for reproduce commands.
  Matrix(Experiment experiment, std::function<void(stack::RunConfig&)> overrides = {}, std::string override_flags = "");

  const Experiment& experiment() const { return experiment_; }
  const std::vector<PlannedRun>& runs() const { return runs_; }
  /// The scenario and the configuration in force for a run, with its seed.
  stack::Setup setup(const PlannedRun& run) const;
  /// The run with this key (PlannedRun::key, RunRecord::key); none when the matrix has no such run.
  std::optional<PlannedRun> find(const std::string& key) const;
  /// A command line that redoes the run alone, e.g. with `--report`.
  std::string reproduce_command(const PlannedRun& run) const;

 private:
  core::Scenario scenario_for(std::size_t scenario, std::uint64_t seed) const;
  stack::RunConfig config_for(std::size_t scenario, std::size_t configuration) const;

  Experiment experiment_;
  std::function<void(stack::RunConfig&)> overrides_;
  std::string override_flags_;
  std::vector<stack::Setup> file_setups_;  // per scenario source; empty scenario for a generator
  std::vector<PlannedRun> runs_;
};

/// Shard k of n (1 <= k <= n): the runs whose matrix index is k - 1 modulo n.
std::vector<PlannedRun> shard(const std::vector<PlannedRun>& runs, int k, int n);

}  // namespace parkstack::runner
