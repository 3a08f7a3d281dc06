#include "parkstack/core/number_text.hpp"

#include <charconv>

namespace parkstack::core {

std::string exact_text(double v) {
  char buf[32];  // the longest shortest form of a double is 24 characters ("-2.2250738585072014e-308")
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return {buf, ec == std::errc{} ? end : buf};
}

}  // namespace parkstack::core
