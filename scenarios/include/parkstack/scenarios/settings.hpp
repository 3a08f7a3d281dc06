#pragma once
// The closed-loop settings a scenario file may carry, as read: a section, a
// key and a value. What the keys mean, their units and ranges belong to the
// module that owns the settings (stack's parameter table); the loader only
// knows the sections' names and that values are numbers or booleans.
#include <array>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "parkstack/core/scenario.hpp"

namespace parkstack::scenarios {

/// The settings sections of a scenario file, in the order the schema lists them.
inline constexpr std::array<std::string_view, 7> kSettingsSections = {
    "controller", "imperfections", "replanning", "safety", "sensing", "simulation", "tracking"};

struct Setting {
  std::string section;  // one of kSettingsSections
  std::string key;
  std::variant<double, bool> value;
  std::string pointer() const { return "/" + section + "/" + key; }  // its JSON pointer
};

/// A scenario and the settings its file carries.
struct ScenarioFile {
  std::string where;  // the file, as named in error messages
  core::Scenario scenario;
  std::vector<Setting> settings;
  std::vector<std::string> notes;  // what the loader changed, one line each (`parkstack info` prints them)
};

}  // namespace parkstack::scenarios
