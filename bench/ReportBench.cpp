// Cost of the report's pieces: one arm frame at the report's size and at 800x600, and the
// figures of one run. (The whole report by stage: `spacearm report --timings`, see
// docs/performance.md.)
#include <benchmark/benchmark.h>

#include <filesystem>

#include "graphics/plot/Fonts.h"
#include "graphics/render/Animation.h"
#include "graphics/render/RendererCache.h"
#include "report/figures/RunFigures.h"
#include "report/frames/ArmFrames.h"
#include "report/frames/CaseFrames.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"

namespace {

using namespace spacearm;

const sim::Trace& stepTrace() {
  static const sim::Trace trace = [] {
    scenario::Scenario sc = scenario::embeddedScenario("paper-step");
    sc.run.duration = 10;
    return scenario::runController(sc, control::ControllerKind::Fsmpid).result.trace;
  }();
  return trace;
}

void armFrame(benchmark::State& state) {
  report::ArmFrameOptions options;
  options.width = static_cast<int>(state.range(0));
  options.height = static_cast<int>(state.range(1));
  const report::ArmFrames frames(model::table4(), stepTrace(), options);
  std::size_t row = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(frames.frame(row).bytes().data());
    row = (row + 7) % frames.rowCount();
  }
}
// Per view; a frame is two views side by side plus the caption.
BENCHMARK(armFrame)
    ->Args({480, 300})
    ->Args({640, 400})
    ->Args({800, 600})
    ->UseRealTime()  // llvmpipe renders on threads of its own
    ->Unit(benchmark::kMillisecond);

void runFigures(benchmark::State& state) {
  const graphics::plot::Fonts fonts;
  report::RunInfo info;
  info.case_name = "paper-step";
  info.controller = "fsmpid";
  const auto dir = std::filesystem::temp_directory_path() / "spacearm-bench-figures";
  for (auto _ : state)
    benchmark::DoNotOptimize(report::writeRunFigures(stepTrace(), info, fonts, dir));
  std::filesystem::remove_all(dir);
}
BENCHMARK(runFigures)->Unit(benchmark::kMillisecond);

}  // namespace

// The pieces of a case's frames as the report makes them (480x300 views, side by side for the
// still frame and filmstrip, overlaid for the 36 animation frames).
report::ArmFrameOptions reportFrameOptions() {
  report::ArmFrameOptions o;
  o.width = 480;
  o.height = 300;
  return o;
}

void caseFramesSetup(benchmark::State& state) {
  for (auto _ : state) {
    const report::ArmFrames frames(model::table4(), stepTrace(), reportFrameOptions());
    benchmark::DoNotOptimize(frames.rowCount());
  }
}
BENCHMARK(caseFramesSetup)->UseRealTime()->Unit(benchmark::kMillisecond);

void caseFilmstrip(benchmark::State& state) {
  const report::ArmFrames frames(model::table4(), stepTrace(), reportFrameOptions());
  for (auto _ : state) benchmark::DoNotOptimize(frames.filmstrip(6).bytes().data());
}
BENCHMARK(caseFilmstrip)->UseRealTime()->Unit(benchmark::kMillisecond);

void caseAnimation(benchmark::State& state) {
  report::ArmFrameOptions overlay = reportFrameOptions();  // as the report animates a case
  overlay.side_by_side = false;
  const report::ArmFrames frames(model::table4(), stepTrace(), overlay);
  for (auto _ : state) benchmark::DoNotOptimize(frames.animation(36, 9).data());
}
BENCHMARK(caseAnimation)->UseRealTime()->Unit(benchmark::kMillisecond);

// A paper case's frame files as the report writes them (report/ReportBuilder.cpp): the still
// frame and the filmstrip side by side, the 36-frame overlay animation, the PNG and WebP
// encoding, with renderers shared from iteration to iteration as from case to case. The CPU
// column is the whole process's, llvmpipe's rasterizer threads included.
void caseFrameFiles(benchmark::State& state) {
  const scenario::Scenario sc = scenario::embeddedScenario("paper-step");
  graphics::render::RendererCache renderers;
  const auto dir = std::filesystem::temp_directory_path() / "spacearm-bench-frames";
  for (auto _ : state) {
    const report::ArmFrames frames(sc.system, stepTrace(), report::caseFrameOptions(sc),
                                   &renderers);
    const report::ArmFrames overlay(sc.system, stepTrace(), report::caseAnimationOptions(sc),
                                    &renderers);
    benchmark::DoNotOptimize(frames.writeAll(dir, "fsmpid", &overlay));
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(caseFrameFiles)->UseRealTime()->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

// Encoding alone, on the frames of caseAnimation: lossy quality 85 at a libwebp method, with a
// key frame at most every N frames (1: every frame a key frame, 0: only the first).
void animationEncode(benchmark::State& state) {
  const report::ArmFrames frames(model::table4(), stepTrace(), reportFrameOptions());
  std::vector<graphics::raster::Image> images;
  for (int i = 0; i < 36; ++i) images.push_back(frames.frame(i * (frames.rowCount() - 1) / 35));
  graphics::render::AnimationOptions o;
  o.lossless = false;
  o.quality = 85;
  o.method = static_cast<int>(state.range(0));
  o.keyframeEvery = static_cast<int>(state.range(1));
  std::size_t bytes = 0;
  for (auto _ : state) bytes = graphics::render::encodeAnimatedWebp(images, o).size();
  state.counters["kB"] = static_cast<double>(bytes) / 1000;
}
BENCHMARK(animationEncode)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({2, 24})
    ->Unit(benchmark::kMillisecond);
