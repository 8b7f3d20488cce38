// Cost of one simulated second of each plant, open loop, at the default integrator setting
// (DOP853 at 1e-12) and, beside it, Simbody's RK-Merson at the same accuracy.
#include <benchmark/benchmark.h>

#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"

namespace {

using namespace spacearm;

void simulatedSecond(benchmark::State& state, const char* case_name, sim::IntegratorMethod method) {
  scenario::Scenario sc = scenario::embeddedScenario(case_name);
  sc.run.duration = 1.0;
  sc.run.integrator.method = method;
  long steps = 0;
  for (auto _ : state) {
    const sim::RunResult r = scenario::runScenario(sc);
    steps += r.steps;
    benchmark::DoNotOptimize(r.trace.rowCount());
  }
  state.counters["steps/sim_s"] =
      benchmark::Counter(static_cast<double>(steps) / static_cast<double>(state.iterations()));
}

constexpr auto kDop853 = sim::IntegratorMethod::Dop853;
constexpr auto kMerson = sim::IntegratorMethod::RungeKuttaMerson;

BENCHMARK_CAPTURE(simulatedSecond, free_floating_sinusoid, "open-loop-sinusoid-free-floating",
                  kDop853)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulatedSecond, free_floating_sinusoid_rk_merson,
                  "open-loop-sinusoid-free-floating", kMerson)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulatedSecond, dem_sinusoid, "open-loop-sinusoid-dem", kDop853)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulatedSecond, dem_sinusoid_rk_merson, "open-loop-sinusoid-dem", kMerson)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulatedSecond, free_floating_tumble, "open-loop-tumble-free-floating", kDop853)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulatedSecond, free_floating_tumble_rk_merson, "open-loop-tumble-free-floating",
                  kMerson)
    ->Unit(benchmark::kMillisecond);

}  // namespace
