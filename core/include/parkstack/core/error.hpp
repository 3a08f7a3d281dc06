#pragma once
// The one exception type for bad input (a scenario file, a CLI argument).
// Its message names where (file, JSON pointer) and what is wrong, on one line.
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

}  // namespace parkstack::core
