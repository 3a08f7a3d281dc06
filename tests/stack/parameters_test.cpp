// The parameter table against its other spellings: the schema file, the
// scenario sections, the range checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "parkstack/core/error.hpp"
#include "parkstack/stack/parameters.hpp"
#include "test_support.hpp"

using namespace parkstack;

namespace {

TEST(Parameters, SchemaFileHoldsExactlyWhatTheTableGenerates) {
  std::ifstream in(test::kScenarioRoot / "scenario.schema.json");
  const auto schema = nlohmann::json::parse(in);
  for (const auto section : scenarios::kSettingsSections) {
    const auto generated = nlohmann::json::parse(stack::section_schema_json(section));
    ASSERT_TRUE(schema["properties"].contains(std::string(section))) << section;
    EXPECT_EQ(schema["properties"][std::string(section)], generated)
        << section << ": regenerate with `parkstack params --schema`";
  }
}

TEST(Parameters, EverySectionHasEntriesAndEveryEntryASection) {
  std::set<std::string_view> used;
  for (const auto& p : stack::parameters()) {
    used.insert(p.section);
    EXPECT_NE(std::find(scenarios::kSettingsSections.begin(), scenarios::kSettingsSections.end(), p.section),
              scenarios::kSettingsSections.end())
        << p.key;
    EXPECT_TRUE((p.number != nullptr) != (p.boolean != nullptr)) << p.key;  // one member, typed
    EXPECT_FALSE(p.doc.empty()) << p.key;
  }
  EXPECT_EQ(used.size(), scenarios::kSettingsSections.size());
}

TEST(Parameters, KeysAndFlagsAreUniqueAndDefaultsInRange) {
  std::set<std::string> keys, flags;
  stack::RunConfig defaults;
  for (const auto& p : stack::parameters()) {
    EXPECT_TRUE(keys.insert(p.scenario_pointer()).second) << p.key;
    EXPECT_TRUE(flags.insert(p.flag_name()).second) << p.flag;
    if (p.is_boolean()) continue;
    const double v = p.number(defaults);
    EXPECT_TRUE(p.min_inclusive ? v >= p.min : v > p.min) << p.key;
    EXPECT_LE(v, p.max) << p.key;
  }
}

TEST(Parameters, EachEntryReachesItsOwnMember) {
  // Setting one entry changes that member and no other entry's.
  for (const auto& p : stack::parameters()) {
    stack::RunConfig c;
    const std::string before = stack::parameters_json(c);
    if (p.is_boolean()) stack::set_parameter(p, c, !p.boolean(c), "test", p.flag_name());
    else stack::set_parameter(p, c, p.max, "test", p.flag_name());
    const auto a = nlohmann::json::parse(before), b = nlohmann::json::parse(stack::parameters_json(c));
    int changed = 0;
    for (const auto& [section, values] : a.items())
      for (const auto& [key, value] : values.items()) changed += b[section][key] != value;
    EXPECT_EQ(changed, 1) << p.key;
    EXPECT_NE(b[std::string(p.section)][std::string(p.key)], a[std::string(p.section)][std::string(p.key)]) << p.key;
  }
}

TEST(Parameters, RangesTypesAndUnknownKeysAreErrorsNamingTheField) {
  stack::RunConfig c;
  const stack::Parameter* speed = stack::find_parameter("controller", "cruise_speed_mps");
  ASSERT_NE(speed, nullptr);
  EXPECT_THROW(stack::set_parameter(*speed, c, 0.0, "f.json", "/controller/cruise_speed_mps"), core::InputError);
  EXPECT_THROW(stack::set_parameter(*speed, c, true, "f.json", "/controller/cruise_speed_mps"), core::InputError);
  try {
    stack::set_parameter(*speed, c, 11.0, "f.json", "/controller/cruise_speed_mps");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "f.json: /controller/cruise_speed_mps: must be in (0, 10] m/s, got 11");
  }
  const stack::Parameter* noise = stack::find_parameter("imperfections", "position_noise_m");
  ASSERT_NE(noise, nullptr);
  EXPECT_NO_THROW(stack::set_parameter(*noise, c, 0.0, "f.json", "x"));  // zero is off, allowed
  EXPECT_THROW(stack::apply_settings({{"tracking", "margin", 0.1}}, c, "f.json"), core::InputError);
  EXPECT_EQ(stack::find_parameter("controller", "nope"), nullptr);
}

}  // namespace
