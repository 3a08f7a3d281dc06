#pragma once
// Runs the parkstack binary and captures its exit code, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

// The folders the helpers below write into, one per test process; removed when it exits.
inline std::filesystem::path helper_dir(const std::string& kind) {
  return std::filesystem::temp_directory_path() / ("parkstack_" + kind + "_" + std::to_string(::getpid()));
}
struct HelperDirsCleanup {
  ~HelperDirsCleanup() {
    std::error_code ec;
    for (const char* kind : {"cli", "sh", "cases"}) std::filesystem::remove_all(helper_dir(kind), ec);
  }
};
inline HelperDirsCleanup helper_dirs_cleanup;

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

/// `env` is prepended to the command line, e.g. "PATH=/nonexistent".
inline CliResult run_cli(const std::string& args, const std::string& env = "") {
  static int counter = 0;
  const auto dir = helper_dir("cli");
  std::filesystem::create_directories(dir);
  const auto out = dir / ("out" + std::to_string(counter));
  const auto err = dir / ("err" + std::to_string(counter++));
  const std::string cmd = (env.empty() ? "" : env + " ") + std::string(PARKSTACK_BINARY) + " " + args + " > " + out.string() + " 2> " + err.string() + " < /dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// Runs any shell command (a tool such as ffprobe) and captures its output.
inline CliResult run_shell(const std::string& command) {
  const auto dir = helper_dir("sh");
  std::filesystem::create_directories(dir);
  const int status = std::system((command + " > " + (dir / "out").string() + " 2> " + (dir / "err").string()).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

inline std::filesystem::path write_temp(const std::string& name, const std::string& content) {
  const auto dir = helper_dir("cases");
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

inline int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}
