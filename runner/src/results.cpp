#include "parkstack/runner/results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "parkstack/core/error.hpp"

namespace parkstack::runner {

using ojson = nlohmann::ordered_json;

namespace {

template <typename T>
ojson or_null(const std::optional<T>& v) {
  return v ? ojson(*v) : ojson(nullptr);
}

template <typename T>
std::optional<T> optional_of(const ojson& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  return j[key].get<T>();
}

}  // namespace

std::string to_json_line(const RunRecord& r) {
  ojson j;
  j["key"] = r.key();
  j["scenario"] = r.scenario;
  j["configuration"] = r.configuration;
  j["seed"] = r.seed;
  j["mode"] = r.mode;
  j["scenario_sha256"] = r.scenario_sha256;
  j["config_hash"] = r.config_hash;
  j["status"] = r.status;
  j["time_to_first_path_s"] = or_null(r.time_to_first_path_s);
  j["cost_m"] = or_null(r.cost_m);
  j["cost_before_opt_m"] = or_null(r.cost_before_opt_m);
  j["cusps"] = r.cusps;
  if (r.reverse_m) j["reverse_m"] = *r.reverse_m;  // with a path: absent otherwise, and in files before it
  j["iterations"] = r.iterations;
  j["tree_size"] = r.tree_size;
  j["rs_solves"] = r.rs_solves;
  j["collision_checks"] = r.collision_checks;
  j["planner_time_s"] = r.planner_time_s;
  j["pass"] = or_null(r.pass);
  j["driven"] = r.driven;
  j["reasons"] = r.reasons;
  j["final_position_error_m"] = or_null(r.final_position_error_m);
  j["final_heading_error_rad"] = or_null(r.final_heading_error_rad);
  j["min_clearance_m"] = or_null(r.min_clearance_m);
  if (r.plan_margin_m) j["plan_margin_m"] = *r.plan_margin_m;  // mode run: absent otherwise, as before it
  j["contacts"] = or_null(r.contacts);
  j["replans"] = or_null(r.replans);
  j["duration_s"] = or_null(r.duration_s);
  j["manoeuvre"] = r.manoeuvre.empty() ? ojson(nullptr) : ojson(r.manoeuvre);
  if (r.safety_stops) {  // a scenario with agents: absent otherwise, so earlier results read the same
    j["agent_min_distance_m"] = r.agent_min_distance_m;
    j["agent_first_echo_s"] = r.agent_first_echo_s;
    j["safety_stops"] = *r.safety_stops;
    j["held_s"] = or_null(r.held_s);
  }
  j["wall_time_s"] = r.wall_time_s;
  j["command"] = r.command;
  return j.dump();
}

std::optional<RunRecord> from_json_line(const std::string& line) {
  ojson j;
  try {
    j = ojson::parse(line);
    RunRecord r;
    r.scenario = j.at("scenario").get<std::string>();
    r.configuration = j.at("configuration").get<std::string>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.mode = j.at("mode").get<std::string>();
    r.scenario_sha256 = j.at("scenario_sha256").get<std::string>();
    r.config_hash = j.at("config_hash").get<std::string>();
    r.status = j.at("status").get<std::string>();
    r.time_to_first_path_s = optional_of<double>(j, "time_to_first_path_s");
    r.cost_m = optional_of<double>(j, "cost_m");
    r.cost_before_opt_m = optional_of<double>(j, "cost_before_opt_m");
    r.cusps = j.at("cusps").get<int>();
    r.reverse_m = optional_of<double>(j, "reverse_m");
    r.iterations = j.at("iterations").get<std::int64_t>();
    r.tree_size = j.at("tree_size").get<std::int64_t>();
    r.rs_solves = j.at("rs_solves").get<std::int64_t>();
    r.collision_checks = j.at("collision_checks").get<std::int64_t>();
    r.planner_time_s = j.at("planner_time_s").get<double>();
    r.pass = optional_of<bool>(j, "pass");
    r.driven = j.at("driven").get<bool>();
    r.reasons = j.at("reasons").get<std::vector<std::string>>();
    r.final_position_error_m = optional_of<double>(j, "final_position_error_m");
    r.final_heading_error_rad = optional_of<double>(j, "final_heading_error_rad");
    r.min_clearance_m = optional_of<double>(j, "min_clearance_m");
    r.plan_margin_m = optional_of<double>(j, "plan_margin_m");
    r.contacts = optional_of<int>(j, "contacts");
    r.replans = optional_of<int>(j, "replans");
    r.duration_s = optional_of<double>(j, "duration_s");
    if (j.contains("manoeuvre") && !j["manoeuvre"].is_null())  // absent in files written before it
      r.manoeuvre = j["manoeuvre"].get<std::map<std::string, double>>();
    if (j.contains("safety_stops")) {
      r.agent_min_distance_m = j.at("agent_min_distance_m").get<std::map<std::string, double>>();
      r.agent_first_echo_s = j.at("agent_first_echo_s").get<std::map<std::string, double>>();
      r.safety_stops = j["safety_stops"].get<int>();
      r.held_s = optional_of<double>(j, "held_s");
    }
    r.wall_time_s = j.at("wall_time_s").get<double>();
    r.command = j.at("command").get<std::string>();
    if (j.at("key").get<std::string>() != r.key()) return std::nullopt;
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// Line by line, not read whole: a results file grows with its runs (the paper's
// 10,000 runs in each of nine cells pass 100 MB), past what a scenario reader takes.
std::vector<RunRecord> read_results(const std::filesystem::path& file, bool repair) {
  std::vector<RunRecord> out;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return out;
  if (std::filesystem::is_directory(file, ec)) throw core::InputError(file.string(), "", "is a directory, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw core::InputError(file.string(), "", "cannot be opened for reading (permission denied?)");
  std::string line;
  std::uintmax_t good_end = 0;  // bytes up to the end of the last good record's line
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const bool ended = !in.eof();  // the line has its newline: a record written whole
    auto record = ended ? from_json_line(line) : std::nullopt;
    if (!record) {
      if (ended && in.peek() != std::char_traits<char>::eof())
        throw core::InputError(file.string(), "line " + std::to_string(line_no),
                               "is not a result record (only the last line may be torn)");
      break;  // a torn last line: the run is redone
    }
    out.push_back(std::move(*record));
    good_end += line.size() + 1;
  }
  if (repair && good_end < std::filesystem::file_size(file, ec) && !ec) std::filesystem::resize_file(file, good_end);
  return out;
}

ResultsAppender::ResultsAppender(const std::filesystem::path& file) : file_(file.string()) {
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw core::InputError(file_, "", std::string("cannot be opened for appending: ") + std::strerror(errno));
}

ResultsAppender::~ResultsAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsAppender::append(const RunRecord& record) {
  const std::string line = to_json_line(record) + "\n";
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw core::EnvironmentError(file_ + ": cannot be written: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

std::vector<RunRecord> sorted_unique(std::vector<RunRecord> records) {
  std::stable_sort(records.begin(), records.end(), [](const RunRecord& a, const RunRecord& b) { return a.key() < b.key(); });
  records.erase(std::unique(records.begin(), records.end(), [](const RunRecord& a, const RunRecord& b) { return a.key() == b.key(); }),
                records.end());
  return records;
}

void write_results(const std::filesystem::path& file, const std::vector<RunRecord>& records) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    for (const auto& r : records) out << to_json_line(r) << '\n';
    if (!out) throw core::InputError(tmp.string(), "", "cannot be written");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw core::InputError(file.string(), "", "cannot be replaced: " + ec.message());
}

}  // namespace parkstack::runner
