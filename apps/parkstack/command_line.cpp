#include "command_line.hpp"

#include "parkstack/core/shell.hpp"

namespace parkstack::app {

namespace {
std::string& stored() {
  static std::string line;
  return line;
}
}  // namespace

void set_command_line(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i ? " " : "") + core::shell_word(argv[i]);
  stored() = line;
}

const std::string& command_line() { return stored(); }

}  // namespace parkstack::app
