#include "parkstack/runner/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "parkstack/core/number_text.hpp"
#include "parkstack/sim/manoeuvre.hpp"
#include "parkstack/stack/provenance.hpp"

namespace parkstack::runner {

namespace {

std::string fmt(const std::optional<double>& v, const char* f) {
  if (!v) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, f, *v);
  return buf;
}

std::optional<double> manoeuvre_median(const Cell& c, const std::string& key) {
  for (const auto& [k, median] : c.manoeuvre_median)
    if (k == key) return median;
  return std::nullopt;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' ? '?' : c;
    }
  }
  return out;
}

// The records of each cell, cells in name order.
std::map<std::pair<std::string, std::string>, std::vector<const RunRecord*>> by_cell(const std::vector<RunRecord>& records) {
  std::map<std::pair<std::string, std::string>, std::vector<const RunRecord*>> cells;
  for (const auto& r : records) cells[{r.scenario, r.configuration}].push_back(&r);
  return cells;
}

}  // namespace

std::optional<double> percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

std::pair<double, double> wilson_interval(int k, int n) {
  if (n == 0) return {0.0, 1.0};
  const double z = 1.959963984540054, p = static_cast<double>(k) / n, nn = n;
  const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z / (1 + z * z / nn) * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::vector<Cell> summarize(const std::vector<RunRecord>& records) {
  std::vector<Cell> out;
  for (const auto& [name, rs] : by_cell(records)) {
    Cell c;
    c.scenario = name.first;
    c.configuration = name.second;
    c.mode = rs.front()->mode;
    std::vector<double> times, costs, ratios;
    int passed = 0;
    for (const RunRecord* r : rs) {
      ++c.runs;
      c.crashed += r->status == "crash";
      if (r->pass.value_or(false)) ++passed;
      if (!r->found()) continue;
      ++c.found;
      if (r->time_to_first_path_s) times.push_back(*r->time_to_first_path_s);
      if (r->cost_m) costs.push_back(*r->cost_m);
      if (r->cost_m && r->cost_before_opt_m && *r->cost_before_opt_m > 0) ratios.push_back(*r->cost_m / *r->cost_before_opt_m);
    }
    if (c.mode == "run") {
      c.passed = passed;
      const auto [lo, hi] = wilson_interval(passed, c.runs);
      c.pass_low = lo;
      c.pass_high = hi;
    }
    c.time_median_s = percentile(times, 0.5);
    c.time_p95_s = percentile(times, 0.95);
    c.time_max_s = percentile(times, 1.0);
    c.cost_median_m = percentile(costs, 0.5);
    c.cost_p95_m = percentile(costs, 0.95);
    c.ratio_p95 = percentile(ratios, 0.95);
    for (const sim::ManoeuvreMetric& m : sim::manoeuvre_metric_table()) {
      std::vector<double> values;
      for (const RunRecord* r : rs)
        if (const auto it = r->manoeuvre.find(m.key); it != r->manoeuvre.end()) values.push_back(it->second);
      c.manoeuvre_median.emplace_back(m.key, percentile(values, 0.5));
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::string summary_text(const std::vector<Cell>& cells) {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line, "%-24s %-22s %7s %7s %-21s %9s %9s %9s %9s %9s %7s %9s %7s\n", "scenario", "configuration",
                "runs", "found%", "pass% [95% CI]", "t_med_s", "t_p95_s", "t_max_s", "cost_med", "cost_p95", "opt_p95", "score_med",
                "rev_med");
  out << line;
  for (const auto& c : cells) {
    const double found = 100.0 * c.found / std::max(1, c.runs);
    std::string pass = "-";
    if (c.passed) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.1f [%.1f, %.1f]", 100.0 * *c.passed / std::max(1, c.runs), 100 * *c.pass_low,
                    100 * *c.pass_high);
      pass = buf;
    }
    std::snprintf(line, sizeof line, "%-24s %-22s %7d %7.1f %-21s %9s %9s %9s %9s %9s %7s %9s %7s\n", c.scenario.c_str(),
                  c.configuration.c_str(), c.runs, found, pass.c_str(), fmt(c.time_median_s, "%.4f").c_str(),
                  fmt(c.time_p95_s, "%.4f").c_str(), fmt(c.time_max_s, "%.4f").c_str(), fmt(c.cost_median_m, "%.2f").c_str(),
                  fmt(c.cost_p95_m, "%.2f").c_str(), fmt(c.ratio_p95, "%.3f").c_str(),
                  fmt(manoeuvre_median(c, "tpcap_score"), "%.0f").c_str(), fmt(manoeuvre_median(c, "reverse_share"), "%.2f").c_str());
    out << line;
  }
  return out.str();
}

std::string summary_csv(const std::vector<Cell>& cells) {
  std::ostringstream out;
  out << "scenario,configuration,mode,runs,found,crashed,passed,pass_low,pass_high,time_median_s,time_p95_s,time_max_s,"
         "cost_median_m,cost_p95_m,opt_ratio_p95";
  for (const sim::ManoeuvreMetric& m : sim::manoeuvre_metric_table()) out << ',' << m.key << "_median";
  out << '\n';
  auto v = [](const std::optional<double>& x) { return x ? core::exact_text(*x) : std::string(); };
  for (const auto& c : cells) {
    out << c.scenario << ',' << c.configuration << ',' << c.mode << ',' << c.runs << ',' << c.found << ',' << c.crashed << ','
        << (c.passed ? std::to_string(*c.passed) : "") << ',' << v(c.pass_low) << ',' << v(c.pass_high) << ','
        << v(c.time_median_s) << ',' << v(c.time_p95_s) << ',' << v(c.time_max_s) << ',' << v(c.cost_median_m) << ','
        << v(c.cost_p95_m) << ',' << v(c.ratio_p95);
    for (const auto& [key, median] : c.manoeuvre_median) out << ',' << v(median);
    out << '\n';
  }
  return out.str();
}

std::string summary_json(const std::vector<Cell>& cells) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  auto v = [](const auto& x) { return x ? nlohmann::ordered_json(*x) : nlohmann::ordered_json(nullptr); };
  for (const auto& c : cells) {
    nlohmann::ordered_json manoeuvre = nlohmann::ordered_json::object();  // medians over the driven runs
    for (const auto& [key, median] : c.manoeuvre_median) manoeuvre[key] = v(median);
    out.push_back({{"scenario", c.scenario}, {"configuration", c.configuration}, {"mode", c.mode}, {"runs", c.runs},
                   {"found", c.found}, {"crashed", c.crashed}, {"passed", v(c.passed)}, {"pass_low", v(c.pass_low)},
                   {"pass_high", v(c.pass_high)}, {"time_median_s", v(c.time_median_s)}, {"time_p95_s", v(c.time_p95_s)},
                   {"time_max_s", v(c.time_max_s)}, {"cost_median_m", v(c.cost_median_m)}, {"cost_p95_m", v(c.cost_p95_m)},
                   {"opt_ratio_p95", v(c.ratio_p95)}, {"manoeuvre_median", manoeuvre}});
  }
  return out.dump(1) + "\n";
}

std::string junit_xml(const std::string& suite, const std::vector<RunRecord>& records) {
  std::ostringstream body;
  int tests = 0, failures = 0, errors = 0;
  for (const auto& [name, rs] : by_cell(records)) {
    ++tests;
    double time = 0.0;
    std::ostringstream issues;
    bool failed = false, crashed = false;
    for (const RunRecord* r : rs) {
      time += r->wall_time_s;
      std::string reasons;
      for (const auto& x : r->reasons) reasons += x + "\n";
      const std::string detail = "seed " + std::to_string(r->seed) + ": " + (r->reasons.empty() ? r->status : r->reasons.front());
      if (r->status == "crash") {
        crashed = true;
        issues << "    <error message=\"" << xml_escape(detail) << "\">" << xml_escape(reasons + "reproduce: " + r->command) << "</error>\n";
      } else if (r->pass && !*r->pass) {
        failed = true;
        issues << "    <failure message=\"" << xml_escape(detail) << "\">" << xml_escape(reasons + "reproduce: " + r->command) << "</failure>\n";
      }
    }
    failures += failed;
    errors += crashed;
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", time);
    body << "  <testcase classname=\"" << xml_escape(suite + "." + name.first) << "\" name=\"" << xml_escape(name.second)
         << "\" time=\"" << t << "\">\n" << issues.str() << "  </testcase>\n";
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"" << xml_escape(suite) << "\" tests=\"" << tests
      << "\" failures=\"" << failures << "\" errors=\"" << errors << "\">\n" << body.str() << "</testsuite>\n";
  return out.str();
}

std::string ompl_log(const std::string& experiment, const std::string& scenario, const std::vector<RunRecord>& records,
                     double total_time_s) {
  std::map<std::string, std::vector<const RunRecord*>> planners;
  std::size_t runs_per_planner = 0;
  for (const auto& r : records)
    if (r.scenario == scenario) planners[r.configuration].push_back(&r);
  for (const auto& [name, rs] : planners) runs_per_planner = std::max(runs_per_planner, rs.size());
  std::ostringstream out;
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::gmtime(&now));
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  double time_limit = 0.0;
  for (const auto& r : records) time_limit = std::max(time_limit, r.planner_time_s);
  out << "parkstack version " << stack::version_text().substr(0, stack::version_text().find(' ')) << "\n"
      << "Experiment " << experiment << "." << scenario << "\n"
      << "Running on " << host << "\n"
      << "Starting at " << date << "\n"
      << "<<<|\nparkstack bench: scenario " << scenario << "\n|>>>\n"
      << "<<<|\n|>>>\n"
      << (records.empty() ? 0 : records.front().seed) << " is the random seed\n"
      << core::exact_text(time_limit) << " seconds per run\n"
      << "0 MB per run\n"
      << runs_per_planner << " runs per planner\n"
      << core::exact_text(total_time_s) << " seconds spent to collect the data\n"
      << planners.size() << " planners\n";
  auto num = [](const std::optional<double>& v) { return v ? core::exact_text(*v) : std::string(); };
  for (const auto& [name, rs] : planners) {
    const bool closed_loop = rs.front()->mode == "run";
    out << name << "\n0 common properties\n" << (closed_loop ? 10 : 9) << " properties for each run\n"
        << "time REAL\nsolved BOOLEAN\ntime to first solution REAL\nbest cost REAL\ncost before optimisation REAL\n"
        << "cusps INTEGER\niterations INTEGER\ngraph states INTEGER\nseed INTEGER\n";
    if (closed_loop) out << "closed loop pass BOOLEAN\n";
    out << rs.size() << " runs\n";
    for (const RunRecord* r : rs) {
      out << num(r->planner_time_s) << "; " << (r->found() ? 1 : 0) << "; " << num(r->time_to_first_path_s) << "; "
          << num(r->cost_m) << "; " << num(r->cost_before_opt_m) << "; " << r->cusps << "; " << r->iterations << "; "
          << r->tree_size << "; " << r->seed << "; ";
      if (closed_loop) out << (r->pass.value_or(false) ? 1 : 0) << "; ";
      out << "\n";
    }
    out << ".\n";
  }
  return out.str();
}

}  // namespace parkstack::runner
