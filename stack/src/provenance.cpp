#include "parkstack/stack/provenance.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>

#include "parkstack/scenarios/load.hpp"
#include "version.hpp"

namespace parkstack::stack {

namespace {

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

FileIdentity identify_file(const std::string& file) { return {file, sha256_hex(scenarios::read_text_file(file))}; }

Provenance collect_provenance(const std::string& scenario_file) { return collect_provenance(identify_file(scenario_file)); }

Provenance collect_provenance(const FileIdentity& scenario) {
  Provenance p;
  p.parkstack_version = detail::kVersion;
  p.git_commit = detail::git_commit();
  p.scenario = scenario;
  p.host = host_name();
  p.cpu_model = cpu_model();
  p.started_utc = utc_now();
  return p;
}

std::string version_text() { return std::string(detail::kVersion) + " (commit " + detail::git_commit() + ")"; }

}  // namespace parkstack::stack
