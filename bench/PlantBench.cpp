// Cost of one simulated second of each plant, open loop, at the default integrator accuracy.
#include <benchmark/benchmark.h>

#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"

namespace {

using namespace spacearm;

void simulatedSecond(benchmark::State& state, const char* case_name) {
  scenario::Scenario sc = scenario::embeddedScenario(case_name);
  sc.run.duration = 1.0;
  long steps = 0;
  for (auto _ : state) {
    const sim::RunResult r = scenario::runScenario(sc);
    steps += r.steps;
    benchmark::DoNotOptimize(r.trace.rowCount());
  }
  state.counters["steps/sim_s"] =
      benchmark::Counter(static_cast<double>(steps) / static_cast<double>(state.iterations()));
}

BENCHMARK_CAPTURE(simulatedSecond, free_floating_sinusoid, "open-loop-sinusoid-free-floating")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulatedSecond, dem_sinusoid, "open-loop-sinusoid-dem")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulatedSecond, free_floating_tumble, "open-loop-tumble-free-floating")
    ->Unit(benchmark::kMillisecond);

}  // namespace
