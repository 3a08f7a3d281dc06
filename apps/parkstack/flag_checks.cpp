#include "flag_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>

#include "parkstack/core/number_text.hpp"

namespace parkstack::app {

using core::finite_number;

CLI::Validator number_check(double min) {
  return CLI::Validator(
      [min](std::string& text) -> std::string {
        const auto v = finite_number(text);
        if (!v) return "'" + text + "' is not a number";
        if (*v < min) {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%g", min);
          return "'" + text + "' is below " + buf;
        }
        return "";
      },
      "NUMBER");
}

CLI::Validator positive_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto v = finite_number(text);
        if (!v) return "'" + text + "' is not a number";
        if (!(*v > 0.0)) return "'" + text + "' must be above 0";
        return "";
      },
      "NUMBER > 0");
}

CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || ec != std::errc{} ||
            end != text.data() + text.size())
          return "'" + text + "' is not a whole number from 0 to 18446744073709551615";
        return "";
      },
      "SEED");
}

CLI::Validator extension_check(const std::string& extension) {
  return CLI::Validator(
      [extension](std::string& text) -> std::string {
        if (!text.ends_with(extension)) return "'" + text + "' must end in " + extension + " (the format it is written in)";
        return "";
      },
      "FILE" + extension);
}

CLI::Validator count_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 18)
          return "'" + text + "' is not a whole number >= 0";
        return "";
      },
      "COUNT");
}

CLI::Validator name_check(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : " | ") + n;
  return CLI::Validator(
      [names, list](std::string& text) -> std::string {
        for (const auto& n : names)
          if (text == n) return "";
        return "'" + text + "' is not one of " + list;
      },
      list);
}

}  // namespace parkstack::app
