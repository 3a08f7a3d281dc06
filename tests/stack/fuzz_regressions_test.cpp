// Every input a fuzzer (fuzz/run) found a bug with, kept under
// tests/fuzz_regressions/<target>/, goes through its reader again: it must now
// be read or refused with an InputError (under ASan/UBSan in .ci/run as well).
#include <gtest/gtest.h>

#include <filesystem>

#include "parkstack/core/error.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/files.hpp"

using namespace parkstack;

namespace {

const std::filesystem::path kFindings = std::filesystem::path(PARKSTACK_SOURCE_DIR) / "tests" / "fuzz_regressions";

// Reads the file as its target would; true when it was refused with InputError.
bool refused(const std::string& target, const std::filesystem::path& file) {
  const std::string text = scenarios::read_text_file(file);
  const core::Scenario scenario;
  try {
    if (target == "trace") (void)stack::parse_trace_csv(text, file.string(), scenario);
    else if (target == "plan") (void)stack::parse_plan(text, file.string(), scenario, true);
    else if (target == "scenario_json") (void)scenarios::parse_json_file(text, file.string());
    else if (target == "tpcap") (void)scenarios::parse_tpcap_file(text, file.string());
    else ADD_FAILURE() << "no reader for the folder " << target;
  } catch (const core::InputError&) {
    return true;
  }
  return false;
}

}  // namespace

TEST(FuzzRegressions, EveryFindingIsReadOrRefusedCleanly) {
  int findings = 0;
  for (const auto& dir : std::filesystem::directory_iterator(kFindings))
    for (const auto& f : std::filesystem::directory_iterator(dir.path())) {
      ++findings;
      (void)refused(dir.path().filename().string(), f.path());  // no crash, no sanitizer report, no other exception
    }
  EXPECT_GE(findings, 1);
}

TEST(FuzzRegressions, ATraceWithNumbersNoIntHoldsIsRefusedNamingTheLine) {
  // fuzz_trace's first finding: replans = 5.6e98 was cast to int (undefined behaviour).
  EXPECT_TRUE(refused("trace", kFindings / "trace" / "replans_beyond_int.csv"));
  const std::string header = stack::kTraceHeader;
  const core::Scenario s;
  for (const char* row : {"0,0,0,0,0,0,1e300,1,0,0,0,0,0", "0,0,0,0,0,0,1,1,2,0,0,0,0", "0,0,0,0,0,0,1,1,0,0,0,0,-1",
                          "0,0,0,0,0,0,1,1,0,0,0,0,0.5"}) {
    try {
      (void)stack::parse_trace_csv(header + "\n" + row + "\n", "t.csv", s);
      ADD_FAILURE() << row << " was read";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("t.csv: line 2: "), std::string::npos) << e.what();
    }
  }
}
