#pragma once
// The Python scripts the reports call (the experiments report, the trace plots),
// and the python3 that runs them.
#include <string>
#include <vector>

namespace parkstack::report {

/// $PARKSTACK_PYTHON, else Debian's /usr/bin/python3 (it has Debian's matplotlib;
/// a python3 earlier on PATH, from pyenv or a venv, may not), else python3.
std::string python();

/// A script shipped with parkstack: an installed library's <prefix>/share/parkstack/NAME,
/// else the source tree's copy (`source_path`, set at build time).
std::string shipped_script(const std::string& name, const std::string& source_path);

/// Runs python on the script with the arguments (each quoted); throws
/// core::EnvironmentError naming the script when it fails.
void run_script(const std::string& script, const std::vector<std::string>& args, const std::string& what);

}  // namespace parkstack::report
