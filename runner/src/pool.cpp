#include "parkstack/runner/pool.hpp"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <chrono>
#include <cstring>
#include <cmath>
#include <new>
#include <stdexcept>
#include <string>

#include "parkstack/core/error.hpp"
#include "parkstack/stack/run.hpp"

namespace parkstack::runner {

namespace {

RunRecord identity(const Matrix& m, const PlannedRun& run) {
  RunRecord r;
  r.scenario = m.experiment().scenarios[run.scenario].name;
  r.configuration = m.experiment().configurations[run.configuration].name;
  r.seed = run.seed;
  r.mode = to_string(m.experiment().mode);
  r.scenario_sha256 = run.scenario_sha256;
  r.config_hash = run.config_hash;
  r.command = m.reproduce_command(run);
  return r;
}

void fill_plan(RunRecord& r, const planner::PlanResult& p) {
  r.status = planner::to_string(p.status);
  r.time_to_first_path_s = p.stats.time_to_first_path_s;
  r.cost_m = p.cost_m;
  r.cost_before_opt_m = p.cost_before_opt_m;
  r.cusps = p.path.cusp_count();
  if (p.status == planner::PlanStatus::found) r.reverse_m = planner::reverse_length_m(p.path);
  r.iterations = p.stats.iterations;
  r.tree_size = p.stats.tree_size;
  r.rs_solves = p.stats.rs_solves;
  r.collision_checks = p.stats.collision_checks;
  r.planner_time_s = p.stats.elapsed_s;
}

// Writes all of a buffer to a pipe; a worker whose parent is gone just stops.
void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(1);
    done += static_cast<std::size_t>(n);
  }
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;            // its messages: "B <i>\n" when it begins run i, "R <json>\n" when it ends
  std::string buffer;
  long current = -1;      // the run it began and has not ended
};

}  // namespace

RunRecord execute_run(const Matrix& m, const PlannedRun& run) {
  const auto start = std::chrono::steady_clock::now();
  RunRecord r = identity(m, run);
  const stack::Setup setup = m.setup(run);
  if (m.experiment().mode == Mode::plan) {
    fill_plan(r, planner::plan(setup.scenario, stack::planner_options(setup.config)));
    if (!r.found()) r.reasons = {"no path: " + r.status};
  } else {
    const stack::RunResult result = stack::run(setup.scenario, setup.config);
    fill_plan(r, *result.plan);
    r.pass = result.pass;
    r.driven = result.driven();
    r.reasons = result.reasons;
    r.plan_margin_m = result.plan_margin_m;
    if (result.driven()) {
      const sim::Verdict& v = result.execution->verdict;
      r.final_position_error_m = v.final_position_error_m;
      r.final_heading_error_rad = v.final_heading_error_rad;
      if (std::isfinite(v.min_clearance_m)) r.min_clearance_m = v.min_clearance_m;
      r.contacts = v.contacts;
      r.replans = v.replans;
      r.duration_s = v.duration_s;
      for (const sim::ManoeuvreMetric& metric : sim::manoeuvre_metric_table()) r.manoeuvre[metric.key] = metric.get(v.manoeuvre);
      if (!setup.scenario.agents.empty()) {
        for (const sim::AgentOutcome& a : v.agents) {
          if (std::isfinite(a.min_distance_m)) r.agent_min_distance_m[a.name] = a.min_distance_m;
          if (a.first_echo_s) r.agent_first_echo_s[a.name] = *a.first_echo_s;
        }
        r.safety_stops = v.safety_stops;
        r.held_s = v.held_s;
      }
    }
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

void run_all(const Matrix& m, const std::vector<PlannedRun>& runs, int jobs,
             const std::function<void(const RunRecord&)>& done) {
  if (jobs <= 1 || runs.size() <= 1) {
    for (const auto& run : runs) done(execute_run(m, run));
    return;
  }
  // The next run to take, shared by the workers.
  auto* next = static_cast<std::atomic<long>*>(
      ::mmap(nullptr, sizeof(std::atomic<long>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
  if (next == MAP_FAILED) throw core::EnvironmentError(std::string("mmap: ") + std::strerror(errno));
  new (next) std::atomic<long>(0);
  const long total = static_cast<long>(runs.size());

  auto spawn = [&]() -> Worker {
    int fds[2];
    if (::pipe(fds) != 0) throw core::EnvironmentError(std::string("pipe: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) throw core::EnvironmentError(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed bench takes its workers with it
      ::close(fds[0]);
      for (long i; (i = next->fetch_add(1)) < total;) {
        write_all(fds[1], "B " + std::to_string(i) + "\n");
        RunRecord r;
        try {
          r = execute_run(m, runs[static_cast<std::size_t>(i)]);
        } catch (const std::exception& e) {
          r = identity(m, runs[static_cast<std::size_t>(i)]);
          r.status = "crash";
          r.reasons = {std::string("crash: ") + e.what()};
        }
        write_all(fds[1], "R " + to_json_line(r) + "\n");
      }
      ::_exit(0);
    }
    ::close(fds[1]);
    return {pid, fds[0], "", -1};
  };

  std::vector<Worker> workers;
  for (int k = 0; k < jobs && k < total; ++k) workers.push_back(spawn());
  while (!workers.empty()) {
    std::vector<pollfd> fds;
    for (const auto& w : workers) fds.push_back({w.fd, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw core::EnvironmentError(std::string("poll: ") + std::strerror(errno));
    }
    for (std::size_t k = 0; k < workers.size();) {
      Worker& w = workers[k];
      if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) {
        ++k;
        continue;
      }
      char buf[65536];
      const ssize_t n = ::read(w.fd, buf, sizeof buf);
      if (n > 0) {
        w.buffer.append(buf, static_cast<std::size_t>(n));
        for (std::size_t nl; (nl = w.buffer.find('\n')) != std::string::npos;) {
          const std::string msg = w.buffer.substr(0, nl);
          w.buffer.erase(0, nl + 1);
          if (msg.rfind("B ", 0) == 0) {
            w.current = std::stol(msg.substr(2));
          } else if (auto r = from_json_line(msg.substr(2))) {
            w.current = -1;
            done(*r);
          }
        }
        ++k;
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      // The worker is gone: a run it began and did not end crashed it.
      ::close(w.fd);
      int status = 0;
      ::waitpid(w.pid, &status, 0);
      const long unfinished = w.current;
      if (unfinished >= 0) {
        RunRecord r = identity(m, runs[static_cast<std::size_t>(unfinished)]);
        r.status = "crash";
        r.reasons = {"crash: the worker " + (WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status))
                                                                 : "exited with status " + std::to_string(WEXITSTATUS(status)))};
        done(r);
      }
      workers.erase(workers.begin() + static_cast<std::ptrdiff_t>(k));
      fds.erase(fds.begin() + static_cast<std::ptrdiff_t>(k));
      if (unfinished >= 0 && next->load() < total) {
        workers.push_back(spawn());  // replace it; poll picks it up next round
        fds.push_back({workers.back().fd, 0, 0});
      }
    }
  }
  ::munmap(next, sizeof(std::atomic<long>));
}

}  // namespace parkstack::runner
