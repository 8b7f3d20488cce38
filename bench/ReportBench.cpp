// Cost of the report's pieces: one arm frame at the report's size and at 800x600, and the
// figures of one run. (The whole report by stage: `spacearm report --timings`, see README.)
#include <benchmark/benchmark.h>

#include <filesystem>

#include "report/ArmFrames.h"
#include "report/RunFigures.h"
#include "report/plot/Fonts.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"

namespace {

using namespace spacearm;

const sim::Trace& stepTrace() {
  static const sim::Trace trace = [] {
    scenario::Scenario sc = scenario::embeddedScenario("paper-step");
    sc.run.duration = 10;
    return scenario::runController(sc, "fsmpid").result.trace;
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
  const plot::Fonts fonts;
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
