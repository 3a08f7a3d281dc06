#pragma once
// A planner setting as a row of a table: its experiment / plan.json key, its
// command-line flag, its help, the member it sets and its range. The CLI
// flags, the experiment keys, the plan.json record and the range checks are
// all made from the tables (hybrid_settings.hpp, quality_settings.hpp).
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>

namespace parkstack::planner {

template <class Options>
struct Setting {
  const char* key;   // experiment key and plan.json key
  const char* flag;  // command-line flag
  const char* help;
  std::variant<double Options::*, int Options::*, bool Options::*> member;
  double min = 0.0;  // inclusive range of a number
  double max = 0.0;
  bool is_switch() const { return std::holds_alternative<bool Options::*>(member); }
  bool is_whole() const { return std::holds_alternative<int Options::*>(member); }
};

/// The row with this key; nullptr when there is none.
template <class Options, std::size_t N>
const Setting<Options>* find_setting(const Setting<Options> (&table)[N], const std::string& key) {
  for (const auto& s : table)
    if (key == s.key) return &s;
  return nullptr;
}

/// A value as given (a number, or true/false for a switch).
using SettingValue = std::variant<double, bool>;

/// Sets one setting; returns what is wrong with the value ("" when it is taken).
template <class Options>
std::string apply_setting(Options& o, const Setting<Options>& s, const SettingValue& v) {
  if (auto* b = std::get_if<bool Options::*>(&s.member)) {
    if (!std::holds_alternative<bool>(v)) return "must be true or false";
    o.**b = std::get<bool>(v);
    return "";
  }
  if (!std::holds_alternative<double>(v)) return "must be a number";
  const double x = std::get<double>(v);
  if (!(x >= s.min && x <= s.max)) {
    char range[64];
    std::snprintf(range, sizeof range, "must be in [%g, %g]", s.min, s.max);
    return range;
  }
  if (auto* i = std::get_if<int Options::*>(&s.member)) {
    if (x != std::floor(x)) return "must be a whole number";
    o.**i = static_cast<int>(x);
  } else {
    o.*std::get<double Options::*>(s.member) = x;
  }
  return "";
}

/// The setting's value in o.
template <class Options>
SettingValue setting_value(const Options& o, const Setting<Options>& s) {
  if (auto* b = std::get_if<bool Options::*>(&s.member)) return o.**b;
  if (auto* i = std::get_if<int Options::*>(&s.member)) return static_cast<double>(o.**i);
  return o.*std::get<double Options::*>(s.member);
}

}  // namespace parkstack::planner
