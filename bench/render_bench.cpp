// Frames per second of the video's work, on the paper scenario's real run at
// 1280x720 (the tree, the paths, the trace growing, the HUD and legend):
// render alone, and render plus the H.264 encode through ffmpeg.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

#include "parkstack/render/gl_context.hpp"
#include "parkstack/render/scene.hpp"
#include "parkstack/render/video.hpp"
#include "parkstack/report/run_pictures.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/run.hpp"

using namespace parkstack;

namespace {

struct PaperRun {
  core::Scenario scenario;
  stack::RunResult result;
  render::SceneLayers plan;
};

report::RunPictures pictures(const PaperRun& run) {
  static const stack::PlanFile none;
  return {run.scenario, run.result, none};
}

const PaperRun& paper_run() {
  static const PaperRun run = [] {
    PaperRun r;
    r.scenario = scenarios::load(std::filesystem::path(PARKSTACK_SOURCE_DIR) / "scenarios/paper/parallel_no_obstacle.json");
    stack::RunConfig config;
    config.planner.record_tree = true;
    r.result = stack::run(r.scenario, config);
    r.plan = report::plan_layers(pictures(r), {});
    return r;
  }();
  return run;
}

void frames(benchmark::State& state, bool encode) {
  const PaperRun& run = paper_run();
  auto gl = render::create_context(render::Backend::osmesa);
  render::SceneRenderer renderer(*gl, run.scenario, run.plan, 1280, 720);
  const std::string file = (std::filesystem::temp_directory_path() / ("parkstack_bench_" + std::to_string(::getpid()) + ".mp4")).string();
  std::optional<render::VideoWriter> video;
  if (encode) video.emplace(file, 1280, 720, 30.0);
  const std::size_t rows = run.result.execution->trace.rows.size();
  std::size_t k = 0;
  for (auto _ : state) {
    const render::Image& image = renderer.render(report::frame_layers(pictures(run), k, false, 2.0));
    if (video) video->write(image);
    benchmark::DoNotOptimize(image.rgba.data());
    k = (k + 7) % rows;  // the video's step at 2x and 30 frames/s (10 ms rows)
  }
  if (video) video->close();
  std::filesystem::remove(file);
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_SceneFrame(benchmark::State& state) { frames(state, false); }
void BM_SceneFrameEncoded(benchmark::State& state) { frames(state, true); }
BENCHMARK(BM_SceneFrame)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SceneFrameEncoded)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
