// The rough edges a new user meets: each one line on stderr, starting
// "parkstack: ", naming what is wrong, exit 2; and --help that says every
// option's default and unit, grouped.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_cli.hpp"
#include "test_support.hpp"

namespace {

const std::string kPaper = (parkstack::test::kScenarioRoot / "paper/parallel_no_obstacle.json").string();

void expect_usage_error(const std::string& args, const std::string& err) {
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << args;
  EXPECT_EQ(r.err, err) << args;
}

TEST(Usage, AMistypedSubcommandGetsDidYouMean) {
  expect_usage_error("plna " + kPaper, "parkstack: unknown subcommand 'plna': did you mean 'plan'? (see --help)\n");
  expect_usage_error("bnech " + kPaper, "parkstack: unknown subcommand 'bnech': did you mean 'bench'? (see --help)\n");
  const CliResult far = run_cli("frobnicate " + kPaper);
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_NE(far.err.find("unknown subcommand 'frobnicate' (the subcommands: validate, info, plan, run,"), std::string::npos) << far.err;
}

TEST(Usage, AFlagOfAnotherSubcommandNamesTheOnesThatTakeIt) {
  expect_usage_error("plan " + kPaper + " --cruise-speed 1",
                     "parkstack: --cruise-speed is not an option of plan (run and bench take it) (see --help)\n");
  expect_usage_error("plan " + kPaper + " --report=out", "parkstack: --report is not an option of plan (run and bench take it) (see --help)\n");
  expect_usage_error("plan " + kPaper + " --no-such-flag", "parkstack: --no-such-flag is not an option of plan (see --help)\n");
}

TEST(Usage, BadValuesAreRefusedBeforeAnyWork) {
  expect_usage_error("plan " + kPaper + " --seed -1",
                     "parkstack: --seed: '-1' is not a whole number from 0 to 18446744073709551615 (see --help)\n");
  expect_usage_error("bench " + kPaper + " --first-seed -3",
                     "parkstack: --first-seed: '-3' is not a whole number from 0 to 18446744073709551615 (see --help)\n");
  expect_usage_error("run " + kPaper + " --max-replans 2.5", "parkstack: --max-replans: '2.5' is not a whole number >= 0 (see --help)\n");
  expect_usage_error("plan " + kPaper + " -o plan.csv",
                     "parkstack: --output: 'plan.csv' must end in .json (the format it is written in) (see --help)\n");
  expect_usage_error("run " + kPaper + " --video run.avi",
                     "parkstack: --video: 'run.avi' must end in .mp4 (the format it is written in) (see --help)\n");
  expect_usage_error("bench " + kPaper + " --results r.json",
                     "parkstack: --results: 'r.json' must end in .jsonl (the format it is written in) (see --help)\n");
}

// A car park that cannot be drawn names the flag to change.
TEST(Usage, ACarParkThatCannotBeDrawnNamesItsFlag) {
  expect_usage_error("generate car-park --min-goal-distance 500 --max-goal-distance 600",
                     "parkstack: command line: --min-goal-distance: no bay lies within the goal distances of the entry\n");
  expect_usage_error("generate car-park --min-goal-distance 50 --max-goal-distance 40",
                     "parkstack: command line: --min-goal-distance: must be from 0 to the largest goal distance\n");
}

TEST(Usage, AFailedWriteSaysTheSystemsReason) {
  expect_usage_error("plan " + kPaper + " --iterations 5 -o /nonexistent_dir/plan.json",
                     "parkstack: /nonexistent_dir/plan.json: (root): cannot be written: No such file or directory\n");
}

TEST(Usage, HelpShowsEachDefaultAndUnitInGroups) {
  const CliResult run = run_cli("run --help");
  ASSERT_EQ(run.exit_code, 0);
  for (const char* group : {"\nPlanner:\n", "\nClosed loop:\n", "\nImperfections:\n", "\nOutputs:\n"})
    EXPECT_NE(run.out.find(group), std::string::npos) << group;
  // A switch that is on: said so, and its flag to turn it off is its own line (not CLI11's "{false}").
  EXPECT_NE(run.out.find("--steer-in-place"), std::string::npos);
  EXPECT_EQ(run.out.find("{false}"), std::string::npos) << run.out;
  const auto steer = run.out.find("--steer-in-place ");
  ASSERT_NE(steer, std::string::npos);
  EXPECT_NE(run.out.substr(steer, run.out.find('\n', run.out.find(']', steer)) - steer).find("[default on]"), std::string::npos);
  EXPECT_NE(run.out.find("[m/s; default 2]"), std::string::npos) << "the cruise speed's unit and default";
  EXPECT_NE(run.out.find("the closed loop's: 25000 (arrt)"), std::string::npos);
  const CliResult plan = run_cli("plan --help");
  EXPECT_NE(plan.out.find("[s; default 10 (the paper's TMAX)]"), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find("[default 0; 5000 with --quality]"), std::string::npos) << "--refine-iterations";
}

}  // namespace
