#include "scripts.hpp"

#include <cstdlib>
#include <filesystem>

#include "parkstack/core/error.hpp"
#include "parkstack/core/shell.hpp"

namespace parkstack::app {

std::string python() {
  if (const char* env = std::getenv("PARKSTACK_PYTHON")) return env;
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

std::string shipped_script(const std::string& name, const std::string& source_path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  const fs::path installed = self.parent_path().parent_path() / PARKSTACK_INSTALL_DATADIR / name;
  if (!error && fs::exists(installed, error)) return installed.string();
  return source_path;
}

void run_script(const std::string& script, const std::vector<std::string>& args, const std::string& what) {
  std::string cmd = core::shell_quoted(python()) + " " + core::shell_quoted(script);
  for (const auto& a : args) cmd += " " + core::shell_quoted(a);
  if (std::system(cmd.c_str()) != 0)
    throw core::EnvironmentError(what + ": " + script + " failed (is python3-matplotlib installed?)");
}

}  // namespace parkstack::app
