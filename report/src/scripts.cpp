#include "parkstack/report/scripts.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#include "parkstack/core/error.hpp"
#include "parkstack/core/shell.hpp"

namespace parkstack::report {

std::string python() {
  if (const char* env = std::getenv("PARKSTACK_PYTHON")) return env;
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

std::string shipped_script(const std::string& name, const std::string& source_path) {
  namespace fs = std::filesystem;
  // Where this library is (the binary's, or Python's, process alike): <prefix>/lib[/<arch>]/.
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&shipped_script), &info) != 0 && info.dli_fname) {
    std::error_code error;
    const fs::path library = fs::canonical(info.dli_fname, error);
    for (fs::path prefix = library.parent_path(); !error && prefix.has_relative_path(); prefix = prefix.parent_path()) {
      const fs::path installed = prefix / PARKSTACK_INSTALL_DATADIR / name;
      if (fs::exists(installed, error)) return installed.string();
      if (prefix == library.parent_path().parent_path().parent_path()) break;  // lib/<arch>/ at most
    }
  }
  return source_path;
}

void run_script(const std::string& script, const std::vector<std::string>& args, const std::string& what) {
  std::string cmd = core::shell_quoted(python()) + " " + core::shell_quoted(script);
  for (const auto& a : args) cmd += " " + core::shell_quoted(a);
  if (std::system(cmd.c_str()) != 0)
    throw core::EnvironmentError(what + ": " + script + " failed (is python3-matplotlib installed?)");
}

}  // namespace parkstack::report
