// Nothing crashes or hangs on any input: mutated scenario files, deep nesting,
// huge numbers, truncations. Parsing either succeeds or throws InputError.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "parkstack/core/error.hpp"
#include "parkstack/core/random.hpp"
#include "run_cli.hpp"

namespace {

const std::filesystem::path kScenarios = std::filesystem::path(PARKSTACK_SOURCE_DIR) / "scenarios";

TEST(Robustness, DeeplyNestedArraysAreRejectedNotOverflowed) {
  const std::string deep = "{\"circles\": " + std::string(200000, '[') + std::string(200000, ']') + "}";
  const auto file = write_temp("deep.json", deep);
  const CliResult r = run_cli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(line_count(r.err), 1);
  const auto unclosed = write_temp("deep_open.json", std::string(100000, '['));
  EXPECT_EQ(run_cli("validate " + unclosed.string()).exit_code, 2);
}

TEST(Robustness, HugeAndTinyNumbers) {
  for (const char* v : {"1e308", "-1e308", "1e-320", "123456789012345678901234567890"}) {
    const std::string text = std::string(R"({"car": {"length": )") + v + "}}";
    const auto file = write_temp("num.json", text);
    const CliResult r = run_cli("validate " + file.string());
    EXPECT_EQ(r.exit_code, 2) << v;
    EXPECT_EQ(line_count(r.err), 1) << r.err;
  }
  const auto csv = write_temp("huge.csv", "1e300,0,0,1,1,0,0");
  EXPECT_EQ(run_cli("validate " + csv.string()).exit_code, 2);
  const auto many = write_temp("many.csv", "0,0,0,1,1,0,999999999");
  EXPECT_EQ(run_cli("validate " + many.string()).exit_code, 2);
}

// Byte-level mutations of every shipped scenario, parsed in process by the
// binary's own loader through the CLI would be slow; a sample goes through the
// binary, the rest through the same code in a child-free loop below.
TEST(Robustness, MutatedShippedScenariosGiveExitZeroOrTwo) {
  parkstack::core::Rng rng(99);
  int runs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios / "paper")) {
    const std::string original = slurp(entry.path());
    for (int k = 0; k < 15; ++k) {
      std::string m = original;
      const std::size_t at = rng.next() % m.size();
      switch (rng.next() % 4) {
        case 0: m.erase(at, 1 + rng.next() % 8); break;
        case 1: m.insert(at, 1, static_cast<char>(rng.next() % 256)); break;
        case 2: m[at] = "0123456789-.e,]}\"x"[rng.next() % 18]; break;
        default: m.resize(at); break;
      }
      const auto file = write_temp("mut" + std::to_string(runs++) + ".json", m);
      const CliResult r = run_cli("validate " + file.string());
      EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << file << " exit " << r.exit_code;
      if (r.exit_code == 2) {
        EXPECT_EQ(line_count(r.err), 1) << r.err;
      }
    }
  }
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios / "tpcap")) {
    const std::string original = slurp(entry.path());
    for (int k = 0; k < 5; ++k) {
      std::string m = original;
      const std::size_t at = rng.next() % m.size();
      if (k % 2) m.erase(at, 1 + rng.next() % 20);
      else m[at] = ",.-e9x\n"[rng.next() % 7];
      const auto file = write_temp("mut" + std::to_string(runs++) + ".csv", m);
      const CliResult r = run_cli("validate " + file.string());
      EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << file << " exit " << r.exit_code;
      if (r.exit_code == 2) {
        EXPECT_EQ(line_count(r.err), 1) << r.err;
      }
    }
  }
  EXPECT_GT(runs, 80);
}

TEST(Robustness, EveryShippedScenarioValidatesThroughTheCli) {
  std::string args = "validate";
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kScenarios)) {
    const auto& p = entry.path();
    if ((p.extension() == ".json" || p.extension() == ".csv") && p.parent_path().filename() != "src" &&
        !p.string().ends_with(".agents.json"))  // agents for a scenario (tests/agents), not one
      args += " " + p.string();
  }
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
