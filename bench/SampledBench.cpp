// A user's arm (tests/arms/ur5-step.toml, the UR5-like arm on its bus) closed loop: the file as
// a user writes it, without [integrator]; and continuous against sampled control (ctc, which
// settles either way) with the integrator the file sets, as the loader resolves it, beside CPodes
// forced on the sampled runs (what they ran on before: a restart at every sample). Integrator
// steps per run in the counters; one ctc evaluation on the arm, what a hold pays per sample.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "ControllerEvaluation.h"
#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"

namespace {

using namespace spacearm;

std::string ur5StepText() {
  std::ifstream in(std::string(SPACEARM_SOURCE_DIR) + "/tests/arms/ur5-step.toml");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text read as if from the file's own folder (its urdf = "..." is relative).
scenario::Scenario ur5Step(const std::string& text) {
  const std::string path = std::string(SPACEARM_SOURCE_DIR) + "/tests/arms/ur5-step.toml";
  return scenario::parseScenario(text, path);
}

// The file without its [integrator] table: what a user's file gets.
std::string withoutIntegrator(std::string text) {
  const auto at = text.find("[integrator]");
  text.erase(at, text.find("\n\n", at) + 2 - at);
  return text;
}

std::string sampledAt(double rate) {
  return "\n[control]\nmode = \"sampled\"\nrate = " + std::to_string(rate) + "\n";
}

void runCase(benchmark::State& state, const scenario::Scenario& sc,
             const std::vector<control::ControllerKind>& controllers) {
  long steps = 0;
  for (auto _ : state)
    for (const auto kind : controllers) {
      const sim::RunResult r = scenario::runController(sc, kind).result;
      steps += r.steps;
      if (!r.ok) state.SkipWithError(r.failure.c_str());
    }
  state.counters["steps"] =
      benchmark::Counter(static_cast<double>(steps) / static_cast<double>(state.iterations()));
}

// fsmpid, pid and ctc, 6 s, as the file lists them, at the default a file without [integrator]
// gets (CPodes at 1e-10; RK-Merson at 1e-12 before: 37-40 s of CPU by `spacearm run`).
void ur5StepDefault(benchmark::State& state) {
  const scenario::Scenario sc = ur5Step(withoutIntegrator(ur5StepText()));
  runCase(state, sc,
          {control::ControllerKind::Fsmpid, control::ControllerKind::Pid,
           control::ControllerKind::Ctc});
}
BENCHMARK(ur5StepDefault)->Unit(benchmark::kMillisecond);

// ctc with the file's cpodes at 1e-10: continuous (arg 0) or sampled at arg Hz (run on
// RK-Merson at 1e-10, as resolved).
void ur5Ctc(benchmark::State& state) {
  const int rate = static_cast<int>(state.range(0));
  const scenario::Scenario sc = ur5Step(ur5StepText() + (rate > 0 ? sampledAt(rate) : ""));
  runCase(state, sc, {control::ControllerKind::Ctc});
}
BENCHMARK(ur5Ctc)->Arg(0)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

// The same sampled runs with CPodes forced past the loader: a BDF restart at every sample.
void ur5CtcSampledOnCpodes(benchmark::State& state) {
  scenario::Scenario sc = ur5Step(ur5StepText() + sampledAt(static_cast<double>(state.range(0))));
  sc.run.integrator.method = sim::IntegratorMethod::CPodes;
  runCase(state, sc, {control::ControllerKind::Ctc});
}
BENCHMARK(ur5CtcSampledOnCpodes)->Arg(100)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);

// The sampled default of a file without [integrator]: RK-Merson at 1e-10.
void ur5CtcSampledDefault(benchmark::State& state) {
  const scenario::Scenario sc =
      ur5Step(withoutIntegrator(ur5StepText()) + sampledAt(static_cast<double>(state.range(0))));
  runCase(state, sc, {control::ControllerKind::Ctc});
}
BENCHMARK(ur5CtcSampledDefault)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

// One ctc evaluation on the UR5-like arm: what a zero-order hold pays once per sample, whatever
// the integrator does in between (6000 of them for 6 s at 1 kHz).
void ur5CtcEvaluation(benchmark::State& state) {
  bench::timeControllerEvaluation(state, ur5Step(ur5StepText()), control::ControllerKind::Ctc, 1.0,
                                  Eigen::VectorXd::LinSpaced(6, -1.2, 1.0),
                                  Eigen::VectorXd::Constant(6, 0.1));
}
BENCHMARK(ur5CtcEvaluation)->Unit(benchmark::kMicrosecond);

}  // namespace
