#pragma once
// The exception types at the boundary. InputError: bad input (a scenario or
// plan file, a CLI argument), naming where (file, JSON pointer or line) and
// what is wrong, on one line. EnvironmentError: the machine lacks or refuses
// something the command needs (an OpenGL context, ffmpeg, a font).
#include <stdexcept>
#include <string>

namespace parkstack::core {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& where, const std::string& field, const std::string& problem)
      : std::runtime_error(one_line(where + ": " + (field.empty() ? "(root)" : field) + ": " + problem)) {}

 private:
  // Input text (keys, parser excerpts) may hold control bytes or be long: the
  // message must stay one printable line.
  static std::string one_line(std::string s) {
    for (char& c : s)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    constexpr std::size_t max_len = 400;
    if (s.size() > max_len) s = s.substr(0, max_len) + "...";
    return s;
  }
};

/// The error for a file that is not JSON: the parser's message without its
/// "[json.exception.parse_error.101] " tag.
inline InputError invalid_json(const std::string& where, std::string parser_message) {
  if (const auto pos = parser_message.find("] "); pos != std::string::npos) parser_message = parser_message.substr(pos + 2);
  return InputError(where, "", "invalid JSON: " + parser_message);
}

class EnvironmentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace parkstack::core
