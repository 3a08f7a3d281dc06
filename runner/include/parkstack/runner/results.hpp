#pragma once
// The results file: one JSON line per run, appended as soon as the run ends
// (one write() a line, so a killed process leaves at most a torn last line).
// Reading it back finds the runs done; a torn last line is cut off and redone.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace parkstack::runner {

struct RunRecord {
  // The key, and what the key stands for.
  std::string scenario, scenario_sha256, configuration, config_hash;
  std::uint64_t seed = 0;
  std::string mode;     // plan | run
  std::string command;  // reproduces the run alone
  // The planner.
  std::string status;   // found | timeout | no_path | invalid_start | invalid_goal | crash
  std::optional<double> time_to_first_path_s, cost_m, cost_before_opt_m;
  int cusps = 0;
  std::optional<double> reverse_m;  // the path's metres in reverse; none without a path
  std::int64_t iterations = 0, tree_size = 0, rs_solves = 0, collision_checks = 0;
  double planner_time_s = 0.0;
  // The closed loop (mode run); pass is none in mode plan.
  std::optional<bool> pass;
  bool driven = false;
  std::vector<std::string> reasons;
  std::optional<double> final_position_error_m, final_heading_error_rad, min_clearance_m, duration_s;
  std::optional<double> plan_margin_m;  // the extra margin the driven plan had (stack::RunResult's)
  std::optional<int> contacts, replans;
  std::map<std::string, double> manoeuvre;  // sim/manoeuvre.hpp's metrics by key; empty when not driven
  // With agents: each one's least distance from the ego (m; absent if never present), and the safety layer's holds.
  std::map<std::string, double> agent_min_distance_m;
  std::map<std::string, double> agent_first_echo_s;  // when each agent first gave a sensor its echo
  std::optional<int> safety_stops;
  std::optional<double> held_s;
  double wall_time_s = 0.0;

  std::string key() const { return scenario_sha256 + ":" + config_hash + ":" + std::to_string(seed); }
  bool found() const { return status == "found"; }
};

/// One line of JSON, without the newline.
std::string to_json_line(const RunRecord& record);
/// The record of a line; nullopt when the line is not a whole record.
std::optional<RunRecord> from_json_line(const std::string& line);

/// The records of a results file (none when it does not exist). A last line
/// that is torn (no newline, or not a record) is cut off the file when
/// `repair`, else ignored; a bad line before the last is a core::InputError.
std::vector<RunRecord> read_results(const std::filesystem::path& file, bool repair);

/// Appends records, one write() each.
class ResultsAppender {
 public:
  explicit ResultsAppender(const std::filesystem::path& file);
  ~ResultsAppender();
  ResultsAppender(const ResultsAppender&) = delete;
  ResultsAppender& operator=(const ResultsAppender&) = delete;
  void append(const RunRecord& record);

 private:
  std::string file_;
  int fd_ = -1;
};

/// Records sorted by key, one per key (the first of equal keys); writes them
/// to a file at once (through a temporary file and a rename).
std::vector<RunRecord> sorted_unique(std::vector<RunRecord> records);
void write_results(const std::filesystem::path& file, const std::vector<RunRecord>& records);

}  // namespace parkstack::runner
