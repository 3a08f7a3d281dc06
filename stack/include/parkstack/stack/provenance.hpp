#pragma once
// Where an output came from: which parkstack, which inputs, which machine.
// Written into plan.json and verdict.json so that a result can be traced and rerun.
#include <filesystem>
#include <string>
#include <string_view>

namespace parkstack::stack {

struct FileIdentity {
  std::string path;    // as given
  std::string sha256;  // of its bytes, lowercase hex
};

struct Provenance {
  std::string parkstack_version;  // the project version
  std::string git_commit;         // of the build; "-dirty" when the tree had changes; "unknown" outside git
  FileIdentity scenario;
  FileIdentity plan;              // an executed plan made elsewhere; empty when planned
  std::string host;               // host name
  std::string cpu_model;          // /proc/cpuinfo's model name
  std::string started_utc;        // ISO 8601
  double wall_time_s = 0.0;       // of the work the file reports: the plan, or the plan, check and drive
  std::string command_line;       // that made it, when it came from the CLI ("" from Python)
};

/// The version, commit, host, CPU and start time; the scenario's identity from its file.
Provenance collect_provenance(const std::string& scenario_file);
/// The same for a scenario that is not a file (built in Python): its identity given.
Provenance collect_provenance(const FileIdentity& scenario);
FileIdentity identify_file(const std::string& file);

/// "0.1.0 (commit abc123)".
std::string version_text();

/// SHA-256 (FIPS 180-4) of bytes, lowercase hex.
std::string sha256_hex(std::string_view bytes);

}  // namespace parkstack::stack
