#include "help_text.hpp"

#include <cstdio>

namespace parkstack::app {

std::string with_default(const std::string& doc, const std::string& unit, const std::string& default_text) {
  return doc + " [" + (unit.empty() ? "" : unit + "; ") + "default " + default_text + "]";
}

std::string default_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace parkstack::app
