#pragma once
// The command line this process was started with, as a shell would read it
// back: for the provenance of what it writes.
#include <string>

namespace parkstack::app {

void set_command_line(int argc, char** argv);
/// "" until set_command_line().
const std::string& command_line();

}  // namespace parkstack::app
