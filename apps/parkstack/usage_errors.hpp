#pragma once
// Usage errors a new user meets, said so that the next command is the right one:
// a mistyped subcommand gets "did you mean", a flag of another subcommand names it.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace parkstack::app {

/// "unknown subcommand 'plna': did you mean 'plan'?" (or the list of subcommands).
std::string unknown_subcommand_text(const CLI::App& app, const std::string& word);

/// CLI11's message, or for a flag that the subcommand (args[0]; args are the
/// command line after the program's name) does not take: "--cruise-speed is not
/// an option of plan (run and bench take it)".
std::string parse_error_text(const CLI::App& app, const CLI::ParseError& error, const std::vector<std::string>& args);

}  // namespace parkstack::app
