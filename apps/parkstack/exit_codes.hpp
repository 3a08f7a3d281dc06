#pragma once
// The exit codes of every subcommand (README "The command line").
namespace parkstack::app::exit_code {
inline constexpr int ok = 0;           // success: a path found, a run passed, a plan checked
inline constexpr int failure = 1;      // an honest failure: no path, a run or a check failed
inline constexpr int bad_input = 2;    // bad input or usage: one line naming the file, the field and the problem
inline constexpr int internal = 3;     // a bug: one line "parkstack: internal error: ..."
inline constexpr int environment = 4;  // the machine lacks something: no OpenGL context, no ffmpeg, no font
}  // namespace parkstack::app::exit_code
