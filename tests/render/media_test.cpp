// Video and report of a real run, probed by tools: ffprobe reports H.264, the
// frame count and duration the trace implies, the requested size; the report's
// HTML references only files that exist.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../cli/run_cli.hpp"
#include "test_support.hpp"

namespace {

const std::string kScenario = (parkstack::test::kScenarioRoot / "examples/perpendicular_reverse.json").string();

double verdict_duration(const std::filesystem::path& dir) {
  const std::string v = slurp(dir / "verdict.json");
  return std::stod(v.substr(v.find("\"duration_s\": ") + 14));
}

std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("parkstack_media_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace

TEST(Video, FfprobeSeesH264OfTheRightSizeLengthAndFrameCount) {
  const auto dir = temp_dir("video");
  const auto mp4 = dir / "run.mp4";
  const CliResult r = run_cli("run " + kScenario + " --iterations 100000 --time-budget 300 --out " + dir.string() +
                              " --video " + mp4.string() + " --fps 10 --playback-speed 8 --width 320 --height 180");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const CliResult probe = run_shell("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                                    "stream=codec_name,width,height,nb_read_frames -of default=nw=1 " + mp4.string());
  EXPECT_NE(probe.out.find("codec_name=h264"), std::string::npos) << probe.out << probe.err;
  EXPECT_NE(probe.out.find("width=320"), std::string::npos);
  EXPECT_NE(probe.out.find("height=180"), std::string::npos);
  // The moving part spans the run at 8x, then one second holds the verdict.
  const double duration = verdict_duration(dir);
  const int expected = static_cast<int>(std::ceil(duration / 8.0 * 10.0)) + 1 + 10;
  EXPECT_NE(probe.out.find("nb_read_frames=" + std::to_string(expected)), std::string::npos) << probe.out << " expected " << expected;
  const CliResult length = run_shell("ffprobe -v error -show_entries format=duration -of default=nw=1:nk=1 " + mp4.string());
  EXPECT_NEAR(std::stod(length.out), expected / 10.0, 0.15) << length.out;  // frames at 10 frames/s
  std::filesystem::remove_all(dir);
}

TEST(Video, OddSizeAndMissingFfmpegAreClearErrors) {
  const auto dir = temp_dir("errors");
  const CliResult odd = run_cli("run " + kScenario + " --video " + (dir / "a.mp4").string() + " --width 321 --height 180");
  EXPECT_EQ(odd.exit_code, 2);
  EXPECT_NE(odd.err.find("even width and height"), std::string::npos) << odd.err;
  EXPECT_EQ(line_count(odd.err), 1);
  const CliResult missing = run_cli("run " + kScenario + " --video " + (dir / "b.mp4").string() + " --width 320 --height 180",
                                    "PATH=/nonexistent");
  EXPECT_EQ(missing.exit_code, 4);  // the environment, not the input
  EXPECT_NE(missing.err.find("parkstack: environment: "), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("ffmpeg"), std::string::npos) << missing.err;
  EXPECT_EQ(line_count(missing.err), 1);
  std::filesystem::remove_all(dir);
}

TEST(Report, ReferencesOnlyFilesThatExist) {
  const auto dir = temp_dir("report");
  const CliResult r = run_cli("run " + kScenario + " --report " + dir.string() + " --fps 5 --playback-speed 10 --width 320 --height 180");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string html = slurp(dir / "index.html");
  int refs = 0;
  for (const std::string attr : {"src=\"", "href=\""})
    for (auto at = html.find(attr); at != std::string::npos; at = html.find(attr, at + 1), ++refs) {
      const auto start = at + attr.size();
      const std::string target = html.substr(start, html.find('"', start) - start);
      EXPECT_TRUE(std::filesystem::exists(dir / target)) << target;
    }
  EXPECT_GE(refs, 4);  // scenario, plan and final images, and the video
  EXPECT_NE(html.find("PASS"), std::string::npos);
  std::filesystem::remove_all(dir);
}
