#pragma once
// Words of a POSIX shell command line: for the commands run through a shell
// (ffmpeg, the Python scripts) and the command line written into provenance.
#include <string>

namespace parkstack::core {

/// s as one word: single-quoted, a quote inside written '\''.
inline std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// s itself where a shell reads it as one word unchanged, else shell_quoted(s).
inline std::string shell_word(const std::string& s) {
  const bool plain = !s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                                       "-_./=:,+@%") == std::string::npos;
  return plain ? s : shell_quoted(s);
}

}  // namespace parkstack::core
