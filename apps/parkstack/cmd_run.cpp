// `parkstack run FILE [opts] [--plan PLAN [--strict]] [--out DIR] [--video FILE.mp4] [--report DIR]`:
// plan (or take a plan made elsewhere), check, execute in closed loop, judge, render.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "command_line.hpp"
#include "commands.hpp"
#include "flag_checks.hpp"
#include "help_text.hpp"
#include "exit_codes.hpp"
#include "plan_options.hpp"
#include "run_flags.hpp"
#include "media_flags.hpp"
#include "parkstack/report/run_report.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/files.hpp"
#include "parkstack/stack/run.hpp"
#include "parkstack/stack/setup.hpp"

namespace parkstack::app {

namespace {

struct RunOptions {
  std::string file, plan, out, video, report, agents;
  bool strict = false, show_sensors = false;
  MediaFlags media;
  PlanFlags plan_flags;
  RunFlags run_flags;
};

// The verdict in one line, and how the run planned (and replans) at its end.
void print_summary(const core::Scenario& s, const stack::RunResult& r, const std::string& mode) {
  if (!r.driven()) {
    std::cout << s.name << ": FAIL: " << (r.reasons.empty() ? "not driven" : r.reasons.front()) << " [" << mode << "]\n";
    return;
  }
  const auto& v = r.execution->verdict;
  std::printf("%s: %s: final error %.3f m / %.4f rad, min clearance %.3f m, %d contact%s, %.1f s, %d gear change%s%s%s [%s]\n",
              s.name.c_str(), r.pass ? "PASS" : "FAIL", v.final_position_error_m, v.final_heading_error_rad,
              v.min_clearance_m, v.contacts, v.contacts == 1 ? "" : "s", v.duration_s, v.gear_changes,
              v.gear_changes == 1 ? "" : "s", r.pass ? "" : "; ", r.pass ? "" : r.reasons.front().c_str(), mode.c_str());
  std::fflush(stdout);
}

}  // namespace

Action add_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  app.add_option("file", o->file, "Scenario file")->required();
  app.add_option("--plan", o->plan, "Execute this plan instead of planning: plan.json, or a CSV x,y,heading[,direction]");
  app.add_option("--agents", o->agents, "Add the agents of this file ({\"agents\": [...]}, as a scenario lists them) to the scenario")
      ->check(extension_check(".json"));
  app.add_flag("--strict", o->strict, "With --plan: do not drive a plan that fails its check (exit 1)");
  app.add_option("--out", o->out, "Write plan.json (when planned), trace.csv and verdict.json into this directory")->group(kOutputsGroup);
  app.add_option("--video", o->video, "Render the run to this MP4 (H.264, via ffmpeg)")->check(extension_check(".mp4"))->group(kOutputsGroup);
  app.add_option("--report", o->report, "Write an HTML report (images, video, metrics) into this directory")->group(kOutputsGroup);
  add_media_flags(app, o->media);
  app.add_flag("--show-sensors", o->show_sensors,
               "With agents: keep every firing of the sensors and draw their rays in the video and the report")
      ->group(kOutputsGroup);
  add_plan_flags(app, o->plan_flags, /*with_seed=*/true, PlanCommand::run);  // closed loop: replans too, with --plan
  add_run_flags(app, o->run_flags);
  return [o] {
    stack::Setup setup = stack::load_setup(o->file);
    if (!o->agents.empty()) scenarios::add_agents_file(setup.scenario, o->agents);
    // A plan made elsewhere is driven, not made; replans plan as run does (as Python's execute()).
    apply_plan_flags(o->plan_flags, setup.config);
    apply_run_flags(o->run_flags, setup.config);
    setup.config.planner.record_tree = true;  // the report and video draw it
    setup.config.sim.record_beams = o->show_sensors;
    const core::Scenario& s = setup.scenario;
    const report::MediaOptions media = to_media_options(o->media);  // checked before the work, not after
    stack::Provenance provenance = stack::collect_provenance(o->file);
    provenance.command_line = command_line();

    stack::RunResult result;
    stack::PlanFile external;
    if (!o->plan.empty()) {
      external = stack::read_plan(o->plan, s);
      provenance.plan = stack::identify_file(o->plan);
      result = stack::execute(s, external.path, setup.config, {o->strict});
    } else {
      result = stack::run(s, setup.config);
    }
    provenance.wall_time_s = result.wall_time_s;

    const report::RunFiles files = report::run_files(result, setup.config, s, provenance);
    if (!o->out.empty()) report::write_run_files(files, stack::make_dir(o->out).string());
    print_summary(s, result, mode_text(stack::planner_options(setup.config)));  // the verdict first, then the pictures
    const report::RunPictures pictures{s, result, external};
    if (!o->report.empty()) {
      report::write_report(pictures, {provenance, setup.config, files}, o->report, media);
      std::cout << o->report << "/index.html: the report\n";
    }
    if (!o->video.empty()) {
      if (!result.driven()) {
        std::cout << o->video << ": not written: nothing was driven\n";
      } else if (!o->report.empty()) {
        // Rendered once, for the report; the copy costs nothing.
        std::filesystem::copy_file(std::filesystem::path(o->report) / "run.mp4", o->video,
                                   std::filesystem::copy_options::overwrite_existing);
        std::cout << o->video << ": the report's video\n";
      } else {
        const int frames = report::write_video(pictures, o->video, media);
        std::cout << o->video << ": " << frames << " frames at " << media.fps << " fps\n";
      }
    }
    return result.pass ? exit_code::ok : exit_code::failure;
  };
}

}  // namespace parkstack::app
