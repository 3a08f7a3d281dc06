#include "parkstack/core/number_text.hpp"

#include <charconv>
#include <cmath>
#include <exception>

namespace parkstack::core {

std::string exact_text(double v) {
  char buf[32];  // the longest shortest form of a double is 24 characters ("-2.2250738585072014e-308")
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return {buf, ec == std::errc{} ? end : buf};
}

std::optional<double> finite_number(const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {  // not a number, or out of range
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace parkstack::core
