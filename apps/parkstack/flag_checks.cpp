#include "flag_checks.hpp"

#include <cmath>
#include <cstdio>

namespace parkstack::app {

CLI::Validator number_check(double min) {
  return CLI::Validator(
      [min](std::string& text) -> std::string {
        std::size_t used = 0;
        double v = 0.0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size() || !std::isfinite(v)) return "'" + text + "' is not a number";
        if (v < min) {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%g", min);
          return "'" + text + "' is below " + buf;
        }
        return "";
      },
      "NUMBER");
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
